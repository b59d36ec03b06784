#include "fusion/DefaultScene.h"

#include "fusion/SceneFrame.h"
#include "fusion/VolumePadding.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

std::pair<double, double> valuePercentiles(const VolumeSequence& s, double loFraction, double hiFraction) {
    std::vector<double> values = signalSamples(s, 0, 200000);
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

std::optional<int> sliceAxis(const VolumeGeometry& g) {
    // One image (one slice over time): along its normal, whatever thickness the file gives it.
    for (const int c : {2, 0, 1})
        if (g.dims[c] == 1 && g.dims[(c + 1) % 3] > 1 && g.dims[(c + 2) % 3] > 1) return c;
    const dvec3 sp = g.spacing;
    const int coarse = sp.z >= sp.x && sp.z >= sp.y ? 2 : (sp.y >= sp.x ? 1 : 0);
    if (sp[coarse] > 1.5 * std::min({sp.x, sp.y, sp.z}) && g.dims[coarse] > 1) return coarse;
    return std::nullopt;
}

namespace {
struct ViewAxes {
    dvec3 forward, up;
};

// Along the slice axis of a grid placed in the world by worldFromTexture, as the images were
// acquired: image rows down, columns right, so into the screen is columns x rows. That is the
// slice axis of the grid's right-handed twin: a left-handed grid (NIfTI qfac = -1, ACDC) is the
// same stack with its k order reversed and is viewed alike; and it is the normal of a tracked
// image whose calibration is not orthogonal.
std::optional<ViewAxes> acquiredAxes(const VolumeGeometry& g, const dmat4& worldFromTexture) {
    const std::optional<int> axis = sliceAxis(g);
    if (!axis) return std::nullopt;
    const dmat3 m(worldFromTexture);
    const int columns = *axis == 0 ? 1 : 0, rows = *axis == 2 ? 1 : 2;  // the second in-plane axis runs down
    return ViewAxes{glm::normalize(glm::cross(m[columns], m[rows])), -glm::normalize(m[rows])};
}

// The reference modality's view axes where it lies at its first frame (with its registration,
// and a tracked plane's pose of that frame); none where it is hidden or has no slice axis.
std::optional<ViewAxes> referenceAxes(const Scene& scene) {
    const VolumeSequence* reference = scene.referenceSequence();
    if (!reference || reference->framePhases.empty()) return std::nullopt;
    const SceneFrame frame = frameAt(scene, reference->framePhases[0]);
    if (!scene.volumes.empty()) {
        for (const VolumeAtPhase& v : frame.volumes)
            if (v.layer == 0) return acquiredAxes(reference->geometry, glm::inverse(v.textureFromWorld));
        return std::nullopt;
    }
    for (const PlaneAtPhase& p : frame.planes)
        if (p.layer == 0) return acquiredAxes(reference->geometry, p.worldFromTexture);
    return std::nullopt;
}
}  // namespace

Camera defaultCamera(const Scene& scene, double fovYDegrees) {
    // The data's bounds: a 3D ultrasound sector in an oblique grid fills a fifth of its box.
    const auto [lo, hi] = scene.worldBounds(Scene::BoundsOf::Signal);
    Camera camera = Camera::standardView(AnatomicalView::Anterior, lo, hi, fovYDegrees);
    // A stack of thick slices (a cine's short-axis stack) or a single image reads best along its
    // slice axis, as the images were acquired. For ACDC's short-axis stacks this is the standard
    // cardiac short-axis view, judged from the pixels: anterior wall and lung up, RV and septum
    // on the left, lateral wall (the patient's left) on the right, diaphragm down, seen from the
    // apex (from the base for patient005, whose header alone is right-handed). ACDC's sforms are
    // not the scanner's geometry (axis-aligned, centred on z = 0, patient005's turned 90 degrees
    // in-plane against the others although their pixels lie alike), so the orientation marker's
    // "P" at the top of these pictures is the header's label, not the anatomy: turning the
    // camera to the header's anterior would show the heart upside down.
    if (const std::optional<ViewAxes> axes = referenceAxes(scene)) {
        camera.eye = camera.target - axes->forward * camera.distance();
        camera.up = axes->up;
    }
    return camera;
}

double defaultHeartRate(const Scene& scene) {
    const VolumeSequence* reference = scene.referenceSequence();
    if (reference && reference->cycleMs > 0.0) {
        const double bpm = 60000.0 / reference->cycleMs;
        if (bpm <= 400.0 && std::isfinite(bpm)) return bpm;
    }
    return 60.0;
}

Scene sceneForVolume(std::shared_ptr<const VolumeSequence> sequence, const std::string& name, const std::string& source) {
    Scene scene;
    VolumeLayer layer;
    layer.name = name;
    layer.source = source;
    layer.transferFunction = presetForData("cardiac-mr", *sequence);
    layer.sequence = std::move(sequence);
    scene.volumes.push_back(std::move(layer));
    scene.camera = defaultCamera(scene);
    scene.playback.bpm = defaultHeartRate(scene);
    return scene;
}

}  // namespace phasecast::fusion
