#include "fusion/registration/PhaseRegistration.h"

#include "fusion/PhaseMapping.h"
#include "fusion/PlaneTexels.h"

#include <algorithm>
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

LayerRegistration registerLayer(const Scene& scene, MovingLayer layer, const std::vector<std::size_t>& selected,
                                const std::optional<dmat4>& start, const IntensityRegistrationOptions& options,
                                const PhaseProgress& progress) {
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
    std::optional<dmat4> neighbour = start;
    for (std::size_t done = 0; done < order.size(); ++done) {
        const PhaseKey& key = keys[order[done]];
        PhaseResult r;
        r.key = key;
        r.start = neighbour ? *neighbour : current.at(key.phase);
        const FixedVolume fixed(mr, key.referenceFrame, options.metric == RegistrationMetric::Lc2);
        r.fit = registerFrame(fixed, movingFrameOf(scene, layer, key), r.start, options);
        out.registration.referenceFromModality[order[done]] = r.fit.referenceFromModality;
        neighbour = r.fit.referenceFromModality;
        out.results.push_back(r);
        if (progress) progress(done + 1, order.size(), out.results.back());
    }
    out.registration.validate();
    return out;
}

}  // namespace phasecast::fusion
