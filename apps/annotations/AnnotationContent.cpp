#include "annotations/AnnotationContent.h"

#include "fusion/ColourMap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phasecast::annotations {

namespace {
constexpr int RampSteps = 24;

std::array<std::uint8_t, 3> bytes(const dvec3& rgb) {
    const dvec3 c = glm::clamp(rgb, 0.0, 1.0) * 255.0 + 0.5;
    return {std::uint8_t(c.r), std::uint8_t(c.g), std::uint8_t(c.b)};
}

// A transfer function's colours over its range, dimmed where it is transparent (as it shows
// over a dark background).
LegendEntry volumeLegend(const fusion::VolumeLayer& layer) {
    LegendEntry e{layer.name, "transfer function", {}};
    const fusion::TransferFunction& tf = layer.transferFunction;
    for (int k = 0; k < RampSteps; ++k) {
        const glm::dvec4 c = tf.evaluate(tf.lo() + (tf.hi() - tf.lo()) * (k + 0.5) / RampSteps);
        e.ramp.push_back(bytes(dvec3(c) * (0.25 + 0.75 * std::sqrt(std::clamp(c.a, 0.0, 1.0)))));
    }
    return e;
}

// A volume as a slice view shows it: its slice style's colour map over the window, not the
// transfer function the 3D view marches (a grey slice beside a red ramp read as another layer).
LegendEntry sliceLegend(const fusion::VolumeLayer& layer, const fusion::LayerSliceStyle& style) {
    LegendEntry e{layer.name, fusion::colourMapLabel(style.colorMap), {}};
    for (int k = 0; k < RampSteps; ++k) e.ramp.push_back(bytes(fusion::colourMapped(style.colorMap, (k + 0.5) / RampSteps)));
    return e;
}

LegendEntry planeLegend(const fusion::PlaneLayer& layer) {
    const bool colour = layer.images && layer.images->components >= 3;
    LegendEntry e{layer.name, colour ? "colour" : fusion::colourMapLabel(layer.colorMap), {}};
    for (int k = 0; k < RampSteps; ++k) {
        const double g = (k + 0.5) / RampSteps;
        e.ramp.push_back(bytes(colour ? dvec3(g) : fusion::colourMapped(layer.colorMap, g)));
    }
    return e;
}
}  // namespace

double cycleMilliseconds(const fusion::Playback& playback) {
    const std::vector<double>& r = playback.rPeaks;
    if (r.size() >= 2) return 1000.0 * (r.back() - r.front()) / double(r.size() - 1);
    return playback.bpm > 0.0 ? 60000.0 / playback.bpm : 1000.0;
}

bool cycleIsAssumed(const fusion::Scene& scene) {
    const fusion::VolumeSequence* reference = scene.referenceSequence();
    if (!reference || !reference->cycleAssumed || !(reference->cycleMs > 0.0) || !scene.playback.rPeaks.empty()) return false;
    return std::abs(cycleMilliseconds(scene.playback) - reference->cycleMs) <= 1e-9 * reference->cycleMs;
}

ViewAnnotations sceneAnnotations(const fusion::Scene& scene, const fusion::SceneFrame& frame) {
    ViewAnnotations a;
    a.phase = frame.phase;
    a.cycleMs = cycleMilliseconds(scene.playback);
    a.cycleAssumed = cycleIsAssumed(scene);
    a.event = fusion::cardiacEventAt(scene, frame.phase);
    const auto shownFrame = [](const fusion::FrameBlend& b) { return b.weight < 0.5 ? b.a : b.b; };
    for (const fusion::VolumeAtPhase& v : frame.volumes) {
        const fusion::VolumeLayer& layer = scene.volumes[v.layer];
        a.frames.push_back({layer.name, shownFrame(v.frames), layer.sequence->frameCount()});
        a.legend.push_back(volumeLegend(layer));
    }
    for (const fusion::MissingFrame& m : fusion::missingFramesAt(scene, frame.phase)) {
        const fusion::VolumeLayer& layer = scene.volumes[m.layer];
        a.frames.push_back({layer.name, m.frame, layer.sequence->frameCount(), true});
    }
    for (const fusion::PlaneAtPhase& p : frame.planes) {
        const fusion::PlaneLayer& layer = scene.planes[p.layer];
        a.frames.push_back({layer.name, shownFrame(p.frames), layer.images->frameCount()});
        a.legend.push_back(planeLegend(layer));
    }
    a.timeless = !a.frames.empty() && std::all_of(a.frames.begin(), a.frames.end(), [](const ModalityFrame& f) { return f.frameCount == 1; });
    return a;
}

ViewAnnotations annotations3d(const fusion::Scene& scene, const fusion::SceneFrame& frame, const fusion::Camera& camera) {
    ViewAnnotations a = sceneAnnotations(scene, frame);
    const fusion::RayBasis b = camera.rayBasis(1.0);
    a.screenRight = glm::normalize(b.rightStep);
    a.screenUp = glm::normalize(b.upStep);
    a.viewDirection = glm::normalize(b.forward);
    return a;
}

ViewAnnotations annotationsForSlice(const fusion::Scene& scene, const fusion::SceneFrame& frame, const dvec3& screenRight,
                                    const dvec3& screenUp, double mmPerPixel) {
    ViewAnnotations a = sceneAnnotations(scene, frame);
    a.screenRight = glm::normalize(screenRight);
    a.screenUp = glm::normalize(screenUp);
    // Screen right, up and into the screen as a camera has them: right = forward x up.
    a.viewDirection = glm::normalize(glm::cross(a.screenUp, a.screenRight));
    a.mmPerPixel = mmPerPixel;
    // The volumes' entries come first in the legend, in the frame's order.
    for (std::size_t i = 0; i < frame.volumes.size() && i < a.legend.size(); ++i) {
        const std::size_t layer = frame.volumes[i].layer;
        a.legend[i] = sliceLegend(scene.volumes[layer], fusion::volumeStyle(scene.workspace, layer));
    }
    return a;
}

std::optional<glm::ivec4> sliceContentRect(const fusion::Scene& scene, const fusion::SceneFrame& frame,
                                           const fusion::ViewSpec& view, const fusion::SliceGeometry& geometry) {
    std::vector<dvec3> corners;
    if (view.kind == fusion::ViewKind::ThreeD) return std::nullopt;
    if (view.kind == fusion::ViewKind::Plane) {
        for (const fusion::PlaneAtPhase& p : frame.planes)
            if (int(p.layer) == view.plane)
                for (int i = 0; i < 4; ++i) corners.push_back(transformPoint(p.worldFromTexture, dvec3(i & 1, i >> 1, 0.5)));
    } else {
        const auto [lo, hi] = fusion::sliceFitBounds(scene, frame);
        for (int i = 0; i < 8; ++i) corners.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    }
    if (corners.empty()) return std::nullopt;
    dvec2 a(std::numeric_limits<double>::max()), b(-std::numeric_limits<double>::max());
    for (const dvec3& c : corners) {
        const dvec2 p = geometry.pixelAt(c);
        a = glm::min(a, p);
        b = glm::max(b, p);
    }
    const ivec2 lo = glm::clamp(ivec2(glm::floor(a)), ivec2(0), geometry.size), hi = glm::clamp(ivec2(glm::ceil(b)), ivec2(0), geometry.size);
    if (hi.x <= lo.x || hi.y <= lo.y) return std::nullopt;
    return glm::ivec4(lo.x, lo.y, hi.x - lo.x, hi.y - lo.y);
}

std::string viewTitle(const fusion::Scene& scene, const fusion::ViewSpec& spec) {
    if (spec.kind == fusion::ViewKind::ThreeD) return "3D";
    if (spec.kind != fusion::ViewKind::Plane) return spec.name();
    const bool named = spec.plane >= 0 && std::size_t(spec.plane) < scene.planes.size() && !scene.planes[std::size_t(spec.plane)].name.empty();
    return "plane: " + (named ? scene.planes[std::size_t(spec.plane)].name : std::to_string(spec.plane));
}

void asSecondaryView(ViewAnnotations& a, std::string title) {
    a.title = std::move(title);
    a.frames.clear();
    a.legend.clear();
    a.event = fusion::CardiacEvent::None;
}

}  // namespace phasecast::annotations
