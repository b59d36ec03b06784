#include "fusion/Scene.h"
#include "fusion/SceneFrame.h"
#include "fusion/VolumePadding.h"

#include <algorithm>
#include <array>
#include <limits>

namespace phasecast::fusion {

std::pair<dvec3, dvec3> Scene::worldBounds(BoundsOf what) const {
    dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    using Corners = std::array<dvec3, 8>;
    const auto add = [&](const dmat4& worldFromTexture, const Corners& box) {
        for (const dvec3& corner : box) {
            const dvec3 p = transformPoint(worldFromTexture, corner);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    };
    Corners unitBox;
    for (int i = 0; i < 8; ++i) unitBox[std::size_t(i)] = dvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    // Each volume's box in its texture coordinates: the unit cube, or the corners of its
    // signal's bounds (over its frames) in its own world, before registration, taken into
    // texture coordinates.
    std::vector<Corners> volumeBox(volumes.size(), unitBox);
    if (what == BoundsOf::Signal)
        for (std::size_t v = 0; v < volumes.size(); ++v) {
            if (!volumes[v].visible || !volumes[v].sequence) continue;
            const auto signal = signalBounds(volumes[v].sequence);
            if (!signal) continue;  // without padding the unit cube stays, exactly
            const auto [slo, shi] = *signal;
            const dmat4 textureFromWorld = volumes[v].sequence->geometry.textureFromWorld();
            for (int i = 0; i < 8; ++i)
                volumeBox[v][std::size_t(i)] = transformPoint(textureFromWorld, dvec3(i & 1 ? shi.x : slo.x, i & 2 ? shi.y : slo.y, i & 4 ? shi.z : slo.z));
        }
    // Every layer's frame phases: a tracked plane moves from frame to frame, and registrations
    // may differ per phase. Thinned to at most 1024 phases (a few ms of work).
    std::vector<double> phases{0.0};
    const auto addPhases = [&](const std::shared_ptr<const VolumeSequence>& s) {
        if (s) phases.insert(phases.end(), s->framePhases.begin(), s->framePhases.end());
    };
    for (const auto& v : volumes) addPhases(v.sequence);
    for (const auto& p : planes) addPhases(p.images);
    std::sort(phases.begin(), phases.end());
    phases.erase(std::unique(phases.begin(), phases.end()), phases.end());
    const std::size_t stride = phases.size() / 1024 + 1;
    for (std::size_t i = 0; i < phases.size(); i += stride) {
        const SceneFrame frame = frameAt(*this, phases[i]);
        for (const auto& v : frame.volumes) add(glm::inverse(v.textureFromWorld), volumeBox[v.layer]);
        for (const auto& p : frame.planes) add(p.worldFromTexture, unitBox);
    }
    if (lo.x > hi.x) return {dvec3(-1.0), dvec3(1.0)};
    return {lo, hi};
}

const VolumeSequence* Scene::referenceSequence() const {
    if (!volumes.empty() && volumes[0].sequence) return volumes[0].sequence.get();
    if (volumes.empty() && !planes.empty() && planes[0].images) return planes[0].images.get();
    return nullptr;
}

std::size_t Scene::referenceFrameCount() const {
    const VolumeSequence* reference = referenceSequence();
    return reference ? std::max<std::size_t>(reference->frameCount(), 1) : 1;
}

double Scene::stepMm() const {
    double finest = std::numeric_limits<double>::max();
    for (const auto& v : volumes) {
        if (!v.visible || !v.sequence) continue;
        const dvec3 s = v.sequence->geometry.spacing;
        finest = std::min({finest, s.x, s.y, s.z});
    }
    if (finest == std::numeric_limits<double>::max()) finest = 1.0;
    // Below 1/20 of a voxel nothing changes but the cost (and the 16384-sample cap would cut
    // rays short).
    return std::max(render.stepScale, 0.05) * finest;
}

std::vector<MissingFrame> missingFramesAt(const Scene& scene, double phase) {
    std::vector<MissingFrame> missing;
    for (std::size_t i = 0; i < scene.volumes.size(); ++i) {
        const VolumeLayer& layer = scene.volumes[i];
        if (!layer.visible || !layer.sequence || layer.sequence->missingFrames.empty()) continue;
        const std::size_t k = nearestFrame(layer.sequence->framePhases, phase);
        if (layer.sequence->frameMissing(k)) missing.push_back({i, k});
    }
    return missing;
}

SceneFrame frameAt(const Scene& scene, double phase) {
    SceneFrame out;
    out.phase = phase;
    for (std::size_t i = 0; i < scene.volumes.size(); ++i) {
        const VolumeLayer& layer = scene.volumes[i];
        if (!layer.visible || !layer.sequence) continue;
        VolumeAtPhase v;
        v.layer = i;
        const std::size_t nearest = nearestFrame(layer.sequence->framePhases, phase);
        if (layer.sequence->frameMissing(nearest)) continue;
        v.frames = layer.interpolateTime ? blendFrames(layer.sequence->framePhases, phase) : FrameBlend{nearest, nearest, 0.0};
        // Blending towards a frame that is not there would draw a stand-in: the nearest alone.
        if (layer.sequence->frameMissing(v.frames.a) || layer.sequence->frameMissing(v.frames.b)) v.frames = {nearest, nearest, 0.0};
        // Without blending the picture is that of one frame: its pose is that frame's too.
        const double posePhase = layer.interpolateTime ? phase : layer.sequence->framePhases[v.frames.a];
        const dmat4 referenceFromModality = layer.registration.at(posePhase);
        v.textureFromWorld = glm::inverse(referenceFromModality * layer.sequence->geometry.worldFromTexture());
        out.volumes.push_back(v);
    }
    for (std::size_t i = 0; i < scene.planes.size(); ++i) {
        const PlaneLayer& layer = scene.planes[i];
        if (!layer.visible || !layer.images) continue;
        PlaneAtPhase p;
        p.layer = i;
        if (layer.interpolateTime) {
            p.frames = blendFrames(layer.images->framePhases, phase);
        } else {
            const std::size_t k = nearestFrame(layer.images->framePhases, phase);
            p.frames = {k, k, 0.0};
        }
        const std::size_t poseFrame = p.frames.weight < 0.5 ? p.frames.a : p.frames.b;
        dmat4 pose(1.0);
        if (layer.worldFromImage.size() == 1) pose = layer.worldFromImage[0];
        else if (poseFrame < layer.worldFromImage.size()) pose = layer.worldFromImage[poseFrame];
        const double posePhase = layer.interpolateTime ? phase : layer.images->framePhases[p.frames.a];
        p.worldFromTexture = layer.registration.at(posePhase) * pose * layer.images->geometry.worldFromTexture();
        out.planes.push_back(p);
    }
    return out;
}

}  // namespace phasecast::fusion
