#include "fusion/DefaultScene.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

std::pair<double, double> robustValueRange(const VolumeSequence& s) {
    const std::size_t n = s.geometry.voxelCount();
    const std::size_t stride = std::max<std::size_t>(1, n / 200000);
    std::vector<double> values;
    values.reserve(n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride) {
        const double v = s.value(0, i, 0);
        if (std::isfinite(v)) values.push_back(v);
    }
    if (values.empty()) return {0.0, 1.0};
    std::sort(values.begin(), values.end());
    const double lo = values[std::size_t(0.005 * (values.size() - 1))];
    double hi = values[std::size_t(0.995 * (values.size() - 1))];
    if (!(hi > lo)) hi = lo + 1.0;
    return {lo, hi};
}

Scene sceneForVolume(std::shared_ptr<const VolumeSequence> sequence, const std::string& name, const std::string& source) {
    Scene scene;
    VolumeLayer layer;
    layer.name = name;
    layer.source = source;
    const auto [lo, hi] = robustValueRange(*sequence);
    layer.transferFunction = TransferFunction::cardiacMr(lo, hi);
    // Opacity per reference length of the finest voxel spacing: the look does not depend on
    // how finely the ray samples.
    const dvec3 sp = sequence->geometry.spacing;
    layer.transferFunction.unitDistanceMm = std::min({sp.x, sp.y, sp.z});
    layer.sequence = std::move(sequence);
    scene.volumes.push_back(std::move(layer));
    const auto [blo, bhi] = scene.worldBounds();
    scene.camera = Camera::standardView(AnatomicalView::Anterior, blo, bhi);
    // A stack of thick slices (a cine's short-axis stack) reads best along its slice axis, as the
    // images were acquired: image rows down, columns right.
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
