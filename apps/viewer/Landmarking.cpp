#include "viewer/Landmarking.h"

#include "viewer/Modality.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace phasecast::app {

bool Landmarking::fit() {
    fitted.reset();
    std::map<double, fusion::PhaseLandmarks> byPhase;
    fusion::LandmarkPairs fittedPairs, targets;
    for (const LandmarkPair& p : pairs) {
        fusion::LandmarkPairs& into = p.target ? targets : byPhase[pooled ? 0.0 : p.phase].pairs;
        byPhase[pooled ? 0.0 : p.phase].phase = pooled ? 0.0 : p.phase;
        into.a.push_back(p.reference);
        into.b.push_back(p.modality);
        if (!p.target) {
            fittedPairs.a.push_back(p.reference);
            fittedPairs.b.push_back(p.modality);
        }
    }
    std::vector<fusion::PhaseLandmarks> phases;
    for (auto& [phi, l] : byPhase)
        if (!l.pairs.a.empty()) phases.push_back(l);
    try {
        if (phases.empty()) throw std::invalid_argument("no landmark pairs to fit");
        fusion::Registration r = fusion::registrationFromLandmarks(phases, fusion::LandmarkFit::Rigid, pooled);
        // FRE and TRE, each pair against the transform of its own phase.
        double fre = 0, tre = 0;
        std::size_t nf = 0, nt = 0;
        for (const LandmarkPair& p : pairs) {
            const dvec3 d = p.reference - transformPoint(r.at(p.phase), p.modality);
            (p.target ? tre : fre) += glm::dot(d, d);
            ++(p.target ? nt : nf);
        }
        freMm = nf ? std::sqrt(fre / nf) : 0.0;
        treMm = nt ? std::sqrt(tre / nt) : std::nan("");
        fitted = std::move(r);
        message.clear();
        return true;
    } catch (const std::invalid_argument& e) {
        message = e.what();
        return false;
    }
}

namespace {

std::string modalityName(const fusion::Scene& scene, std::size_t i) {
    const ModalityRef m = modalityAt(scene, i);
    return m.plane ? scene.planes[m.index].name : scene.volumes[m.index].name;
}

}  // namespace

void loadLandmarks(Landmarking& landmarks, const fusion::Scene& scene) {
    if (scene.landmarks.empty()) return;
    const std::optional<std::size_t> m = findModality(scene, scene.landmarks.front().modality);
    if (!m) return;
    landmarks.modality = *m;
    landmarks.pairs.clear();
    for (const fusion::SceneLandmark& l : scene.landmarks)
        if (l.modality == scene.landmarks.front().modality)
            landmarks.pairs.push_back({l.phase, l.reference, l.moving, l.target});
}

void storeLandmarks(const Landmarking& landmarks, fusion::Scene& scene) {
    if (landmarks.modality == 0 || landmarks.modality >= modalityCount(scene)) return;
    const std::string name = modalityName(scene, landmarks.modality);
    std::erase_if(scene.landmarks, [&](const fusion::SceneLandmark& l) { return l.modality == name; });
    for (const LandmarkPair& p : landmarks.pairs) scene.landmarks.push_back({name, p.phase, p.reference, p.modality, p.target});
}

}  // namespace phasecast::app
