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

bool thickSliceStack(const VolumeSequence& s) {
    const std::optional<int> axis = sliceAxis(s.geometry);
    if (!axis || s.isPlanar() || s.geometry.dims[*axis] <= 1) return false;
    const dvec3 sp = s.geometry.spacing;
    return sp[*axis] >= 3.0 * std::min(sp[(*axis + 1) % 3], sp[(*axis + 2) % 3]);
}

bool hasThickSliceReference(const Scene& scene) {
    const VolumeSequence* reference = scene.referenceSequence();
    return reference && !scene.volumes.empty() && thickSliceStack(*reference);
}

Camera layoutCamera(const Scene& scene, LayoutKind layout) {
    const Camera plain = defaultCamera(scene, scene.camera.fovYDegrees);
    if (layout != LayoutKind::TwoByTwo && layout != LayoutKind::OnePlusThree) return plain;
    const auto [lo, hi] = scene.worldBounds(Scene::BoundsOf::Signal);  // fitted as defaultCamera is
    return Camera::standardView(AnatomicalView::Inferior, lo, hi, scene.camera.fovYDegrees);
}

namespace {
bool sameCamera(const Camera& a, const Camera& b) {
    const double tolerance = 1e-6 * std::max(1.0, a.distance());
    return glm::length(a.eye - b.eye) <= tolerance && glm::length(a.target - b.target) <= tolerance &&
           glm::length(glm::normalize(a.up) - glm::normalize(b.up)) <= 1e-9 && a.fovYDegrees == b.fovYDegrees;
}
}  // namespace

void applyLayout(Scene& scene, LayoutKind layout) {
    const Camera before = layoutCamera(scene, scene.workspace.layout);
    scene.workspace.layout = layout;
    scene.workspace.views.clear();
    if (!sameCamera(scene.camera, before)) return;  // the user's camera
    const Camera after = layoutCamera(scene, layout);
    for (VolumeLayer& v : scene.volumes) {
        if (!v.sequence) continue;
        const std::optional<ClipPlane> oldCut = acquiredSliceCut(*v.sequence, before);
        const std::optional<ClipPlane> newCut = acquiredSliceCut(*v.sequence, after);
        if (oldCut && newCut && v.clipping.planes.size() == 1 && v.clipping.planes[0] == *oldCut) v.clipping.planes = {*newCut};
    }
    scene.camera = after;
}

double defaultHeartRate(const Scene& scene) {
    const VolumeSequence* reference = scene.referenceSequence();
    if (reference && reference->cycleMs > 0.0) {
        const double bpm = 60000.0 / reference->cycleMs;
        if (bpm <= 400.0 && std::isfinite(bpm)) return bpm;
    }
    return 60.0;
}

namespace {
// A cine short-axis stack as cardiac MR acquires it: a few slices (more than 3) 6 mm or more
// apart, at least 3 times their pixel size (ACDC: 10 mm over 1.4-1.9 mm pixels). Other
// anisotropic grids (a resampled volume, a test grid of 5.7 mm over 2.3 mm) keep the plain
// defaults: their middle slice is nothing in particular.
std::optional<int> shortAxisStackAxis(const VolumeSequence& s) {
    const std::optional<int> axis = sliceAxis(s.geometry);
    if (!axis || s.isPlanar() || s.geometry.dims[*axis] <= 3) return std::nullopt;
    const dvec3 sp = s.geometry.spacing;
    const double pitch = sp[*axis], pixel = std::min(sp[(*axis + 1) % 3], sp[(*axis + 2) % 3]);
    if (pitch < 6.0 || pitch < 3.0 * pixel) return std::nullopt;
    return axis;
}

// The cardiac-MR window of a short-axis stack from the middle of its slices: the stack is planned
// on the left ventricle, which its centre holds, and the chest wall's fat at its edge (patient006
// of ACDC: the brightest half percent) would otherwise push the cavity's blood to dark red. The
// 1st and 99.5th percentiles (presetWindow) of frame 0 over the central half of each slice.
std::optional<std::pair<double, double>> centralStackWindow(const VolumeSequence& s) {
    const std::optional<int> axis = shortAxisStackAxis(s);
    if (!axis || s.components != 1 || s.frames.empty() || !s.frames[0]) return std::nullopt;
    const ivec3 d = s.geometry.dims;
    ivec3 lo(0), hi = d;
    for (int c = 0; c < 3; ++c)
        if (c != *axis) lo[c] = d[c] / 4, hi[c] = d[c] - d[c] / 4;
    std::vector<double> values;
    for (int z = lo.z; z < hi.z; ++z)
        for (int y = lo.y; y < hi.y; ++y)
            for (int x = lo.x; x < hi.x; ++x) values.push_back(s.value(0, (std::size_t(z) * d.y + y) * d.x + x));
    if (values.size() < 100) return std::nullopt;
    const auto at = [&](double f) {
        const auto k = values.begin() + std::ptrdiff_t(f * double(values.size() - 1));
        std::nth_element(values.begin(), k, values.end());
        return *k;
    };
    const double a = at(0.01), b = at(0.995);
    if (!(b > a)) return std::nullopt;
    return std::pair{a, b};
}
}  // namespace

std::optional<ClipPlane> acquiredSliceCut(const VolumeSequence& s, const Camera& camera) {
    const std::optional<int> axis = shortAxisStackAxis(s);
    if (!axis) return std::nullopt;
    dvec3 index = dvec3(s.geometry.dims - 1) * 0.5;
    index[*axis] = std::floor(index[*axis]);  // on a slice, not between two
    return ClipPlane{transformPoint(s.geometry.worldFromIndex(), index), glm::normalize(camera.target - camera.eye), true};
}

const char* defaultPreset(const VolumeSequence& s) {
    return !s.isPlanar() && paddingValue(s) ? "ultrasound" : "cardiac-mr";
}

Scene sceneForVolume(std::shared_ptr<const VolumeSequence> sequence, const std::string& name, const std::string& source) {
    Scene scene;
    VolumeLayer layer;
    layer.name = name;
    layer.source = source;
    layer.transferFunction = presetForData(defaultPreset(*sequence), *sequence);
    if (const auto window = centralStackWindow(*sequence)) {
        const double unit = layer.transferFunction.unitDistanceMm;
        layer.transferFunction = TransferFunction::preset("cardiac-mr", window->first, window->second);
        layer.transferFunction.unitDistanceMm = unit;
    }
    layer.sequence = std::move(sequence);
    const bool singleImage = layer.sequence->isPlanar();
    scene.volumes.push_back(std::move(layer));
    scene.camera = defaultCamera(scene);
    scene.playback.bpm = defaultHeartRate(scene);
    // A single image over time (a 2D cine MR, an ultrasound cine opened alone) reads as the image
    // itself, every grey level of it, in a slice view as acquired: volume-rendered through the
    // cardiac preset it lost most of them (issue 22). The camera stays for a switch to 3D.
    if (singleImage) scene.workspace.views = {ViewState{ViewSpec{ViewKind::Acquired}}};
    // A short-axis stack seen along its slice axis shows its first slices, chest wall and liver,
    // in front of the heart, and ED and ES look alike: the MR is cut open at its middle slice,
    // so that the picture starts at the mid-ventricular short axis with both cavities in it
    // (issue 22). Its own clip plane: planes added later stay whole.
    if (const std::optional<ClipPlane> cut = acquiredSliceCut(*scene.volumes[0].sequence, scene.camera))
        scene.volumes[0].clipping.planes = {*cut};
    return scene;
}

}  // namespace phasecast::fusion
