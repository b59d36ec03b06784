#include "fusion/registration/PhaseRegistration.h"

#include "fusion/PhaseMapping.h"
#include "fusion/PlaneTexels.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

std::optional<MovingLayer> findMovingLayer(const Scene& scene, const std::string& name) {
    for (std::size_t i = 0; i < scene.planes.size(); ++i)
        if (scene.planes[i].name == name) return MovingLayer{true, i};
    for (std::size_t i = 1; i < scene.volumes.size(); ++i)
        if (scene.volumes[i].name == name) return MovingLayer{false, i};
    return std::nullopt;
}

namespace {

const VolumeSequence& imagesOf(const Scene& scene, MovingLayer layer) {
    const auto& images = layer.plane ? scene.planes.at(layer.index).images : scene.volumes.at(layer.index).sequence;
    if (!images || images->frames.empty()) throw std::invalid_argument("registration: the moving layer has no frames");
    return *images;
}

const Registration& registrationOf(const Scene& scene, MovingLayer layer) {
    return layer.plane ? scene.planes[layer.index].registration : scene.volumes[layer.index].registration;
}

const VolumeSequence& referenceOf(const Scene& scene) {
    if (scene.volumes.empty() || !scene.volumes[0].sequence || scene.volumes[0].sequence->frames.empty())
        throw std::invalid_argument("registration: the scene has no reference volume");
    return *scene.volumes[0].sequence;
}

}  // namespace

std::vector<PhaseKey> registrationKeys(const Scene& scene, MovingLayer layer) {
    const VolumeSequence& moving = imagesOf(scene, layer);
    const VolumeSequence& mr = referenceOf(scene);
    std::vector<PhaseKey> keys;
    const std::vector<double>& phases = moving.frameCount() > 1 ? moving.framePhases : mr.framePhases;
    for (std::size_t k = 0; k < phases.size(); ++k) {
        PhaseKey key;
        key.phase = phases[k];
        key.movingFrame = moving.frameCount() > 1 ? k : 0;
        key.referenceFrame = nearestFrame(mr.framePhases, key.phase);
        keys.push_back(key);
    }
    std::stable_sort(keys.begin(), keys.end(), [](const PhaseKey& a, const PhaseKey& b) { return a.phase < b.phase; });
    // A registration holds one transform per distinct phase.
    keys.erase(std::unique(keys.begin(), keys.end(), [](const PhaseKey& a, const PhaseKey& b) { return a.phase == b.phase; }),
               keys.end());
    return keys;
}

MovingFrame movingFrameOf(const Scene& scene, MovingLayer layer, const PhaseKey& key) {
    MovingFrame m;
    m.images = &imagesOf(scene, layer);
    m.frame = key.movingFrame;
    dmat4 pose(1.0);
    if (layer.plane) {
        const PlaneLayer& p = scene.planes[layer.index];
        if (p.worldFromImage.size() == 1) pose = p.worldFromImage[0];
        else if (key.movingFrame < p.worldFromImage.size()) pose = p.worldFromImage[key.movingFrame];
        // The sector the renderer shows: the mask of the plane's texels.
        const PlaneTexels texels = planeTexels(*m.images, key.movingFrame, p.sector, p.fan);
        m.sector.resize(std::size_t(texels.width) * std::size_t(texels.height));
        for (int y = 0; y < texels.height; ++y)
            for (int x = 0; x < texels.width; ++x) m.sector[std::size_t(y) * texels.width + x] = texels.inSector(x, y);
    } else {
        // A 3D ultrasound volume: its scanned region is where it is non-zero.
        m.sector.resize(m.images->geometry.voxelCount());
        for (std::size_t i = 0; i < m.sector.size(); ++i) m.sector[i] = m.images->value(key.movingFrame, i) != 0.0;
    }
    m.modalityFromIndex = pose * m.images->geometry.worldFromIndex();
    return m;
}

IntensityRegistrationOptions layerRegistrationOptions(const Scene& scene, MovingLayer layer, RegistrationMetric metric) {
    const MovingFrame frame = movingFrameOf(scene, layer, registrationKeys(scene, layer).at(0));
    const bool volume = !layer.plane && frame.images->geometry.dims.z > 1;
    double spacing = INFINITY;
    for (int axis = 0; axis < (volume ? 3 : 2); ++axis) spacing = std::min(spacing, glm::length(dvec3(frame.modalityFromIndex[axis])));
    return realUltrasoundOptions(metric, spacing, volume);
}

LandmarkCheck layerLandmarks(const Scene& scene, const std::string& layerName) {
    LandmarkCheck check;
    for (const SceneLandmark& l : scene.landmarks) {
        if (l.modality != layerName) continue;
        LandmarkPairs& pairs = l.target ? check.targets : check.fit;
        pairs.a.push_back(l.reference);
        pairs.b.push_back(l.moving);
    }
    return check;
}

LayerRegistration registerLayer(const Scene& scene, MovingLayer layer, const std::vector<std::size_t>& selected,
                                const std::optional<dmat4>& start, const IntensityRegistrationOptions& options,
                                const PhaseProgress& progress, const LayerPolicy& policy) {
    const std::vector<PhaseKey> keys = registrationKeys(scene, layer);
    std::vector<std::size_t> order = selected;
    if (order.empty())
        for (std::size_t k = 0; k < keys.size(); ++k) order.push_back(k);
    for (const std::size_t k : order)
        if (k >= keys.size())
            throw std::invalid_argument("registration: phase " + std::to_string(k) + " does not exist (" +
                                        std::to_string(keys.size()) + " phases)");
    std::sort(order.begin(), order.end());
    const Registration& current = registrationOf(scene, layer);
    const VolumeSequence& mr = referenceOf(scene);
    LayerRegistration out;
    for (const PhaseKey& key : keys) {
        out.registration.phases.push_back(key.phase);
        out.registration.referenceFromModality.push_back(current.at(key.phase));
    }
    const LandmarkCheck landmarks =
        layerLandmarks(scene, layer.plane ? scene.planes[layer.index].name : scene.volumes[layer.index].name);
    // The start of the next key: the last good result, else the given start.
    std::optional<dmat4> lastGood = start;
    for (std::size_t done = 0; done < order.size(); ++done) {
        const PhaseKey& key = keys[order[done]];
        PhaseResult r;
        r.key = key;
        r.start = lastGood ? *lastGood : current.at(key.phase);
        const FixedVolume fixed(mr, key.referenceFrame, metricNeedsGradient(options.metric));
        r.fit = registerFrame(fixed, movingFrameOf(scene, layer, key), r.start, options);
        if (!landmarks.empty()) judgeLandmarks(r.fit.verdict, landmarks, r.start, r.fit.referenceFromModality, options.verdict);
        const bool poor = r.fit.verdict.poor();
        r.applied = !poor || policy.acceptPoor;
        if (r.applied) out.registration.referenceFromModality[order[done]] = r.fit.referenceFromModality;
        if (!poor) lastGood = r.fit.referenceFromModality;
        out.results.push_back(r);
        if (progress) progress(done + 1, order.size(), out.results.back());
    }
    out.registration.validate();
    return out;
}

}  // namespace phasecast::fusion
