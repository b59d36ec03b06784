#include "fusion/DefaultScene.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

std::pair<double, double> valuePercentiles(const VolumeSequence& s, double loFraction, double hiFraction) {
    const std::size_t n = s.geometry.voxelCount();
    const std::size_t stride = std::max<std::size_t>(1, n / 200000);
    std::vector<double> values;
    values.reserve(n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride) {
        const double v = s.value(0, i, 0);
        if (std::isfinite(v)) values.push_back(v);
    }
    if (values.empty()) return {0.0, 1.0};
    const auto at = [&](double f) {
        const auto k = values.begin() + std::ptrdiff_t(std::clamp(f, 0.0, 1.0) * double(values.size() - 1));
        std::nth_element(values.begin(), k, values.end());
        return *k;
    };
    const double lo = at(loFraction);
    double hi = at(hiFraction);
    if (!(hi > lo)) hi = lo + 1.0;
    return {lo, hi};
}

std::pair<double, double> robustValueRange(const VolumeSequence& s) { return valuePercentiles(s, 0.005, 0.995); }

std::pair<double, double> presetWindow(const std::string& preset, const VolumeSequence& s) {
    if (preset == "cardiac-mr" || preset == "grayscale") return valuePercentiles(s, 0.01, 0.995);
    return robustValueRange(s);
}

TransferFunction presetForData(const std::string& preset, const VolumeSequence& s) {
    const auto [lo, hi] = presetWindow(preset, s);
    TransferFunction tf = TransferFunction::preset(preset, lo, hi);
    const dvec3 sp = s.geometry.spacing;
    tf.unitDistanceMm = std::min({sp.x, sp.y, sp.z});
    return tf;
}

Scene sceneForVolume(std::shared_ptr<const VolumeSequence> sequence, const std::string& name, const std::string& source) {
    Scene scene;
    VolumeLayer layer;
    layer.name = name;
    layer.source = source;
    layer.transferFunction = presetForData("cardiac-mr", *sequence);
    const dvec3 sp = sequence->geometry.spacing;
    layer.sequence = std::move(sequence);
    scene.volumes.push_back(std::move(layer));
    const auto [blo, bhi] = scene.worldBounds();
    scene.camera = Camera::standardView(AnatomicalView::Anterior, blo, bhi);
    // A stack of thick slices (a cine's short-axis stack) reads best along its slice axis, as the
    // images were acquired: image rows down, columns right. For ACDC's short-axis stacks this is
    // the standard cardiac short-axis view, judged from the pixels: anterior wall and lung up, RV
    // and septum on the left, lateral wall (the patient's left) on the right, diaphragm down,
    // seen from the apex (from the base for patient005, whose header alone is right-handed).
    // ACDC's sforms are not the scanner's geometry (axis-aligned, centred on z = 0, patient005's
    // turned 90 degrees in-plane against the others although their pixels lie alike), so the
    // orientation marker's "P" at the top of these pictures is the header's label, not the
    // anatomy: turning the camera to the header's anterior would show the heart upside down.
    const VolumeGeometry& g = scene.volumes[0].sequence->geometry;
    const int coarse = sp.z >= sp.x && sp.z >= sp.y ? 2 : (sp.y >= sp.x ? 1 : 0);
    if (sp[coarse] > 1.5 * std::min({sp.x, sp.y, sp.z}) && g.dims[coarse] > 1) {
        // Along the slice axis of the grid's right-handed twin: a left-handed grid (NIfTI qfac
        // = -1, ACDC) is the same stack with its k order reversed and must be viewed alike.
        const dvec3 axis = g.direction[coarse] * (glm::determinant(g.direction) < 0.0 ? -1.0 : 1.0);
        const int rows = coarse == 2 ? 1 : 2;  // the second in-plane axis runs down the image
        const dvec3 rowAxis = g.direction[rows];
        scene.camera.eye = scene.camera.target - axis * scene.camera.distance();
        scene.camera.up = -rowAxis;
    }
    scene.playback.bpm = 60.0;
    return scene;
}

}  // namespace phasecast::fusion
