#include "viewer/Landmarking.h"

#include "viewer/Modality.h"

#include <cmath>
#include <cstdio>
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

std::string Landmarking::fitSummary() const {
    char text[160];
    if (std::isnan(treMm)) std::snprintf(text, sizeof text, "FRE %.1f mm, TRE: no targets", freMm);
    else std::snprintf(text, sizeof text, "FRE %.1f mm, TRE %.1f mm", freMm, treMm);
    std::string out = text;
    if (poorFit()) {
        std::snprintf(text, sizeof text, ": poor (FRE > %.1f mm or TRE > %.1f mm)", kPoorFreMm, kPoorTreMm);
        out += text;
    }
    return out;
}

void Landmarking::addPair(const LandmarkPair& pair) {
    std::vector<LandmarkPair> before = pairs;
    pairs.push_back(pair);
    history.record(std::move(before), "add pair " + std::to_string(pairs.size()));
}

void Landmarking::erasePair(std::size_t i) {
    if (i >= pairs.size()) throw std::out_of_range("no landmark pair " + std::to_string(i + 1));
    std::vector<LandmarkPair> before = pairs;
    pairs.erase(pairs.begin() + std::ptrdiff_t(i));
    history.record(std::move(before), "delete pair " + std::to_string(i + 1));
}

void Landmarking::movePoint(std::size_t i, bool reference, const dvec3& to) {
    if (i >= pairs.size()) throw std::out_of_range("no landmark pair " + std::to_string(i + 1));
    std::vector<LandmarkPair> before = pairs;
    LandmarkPair& p = pairs[i];
    (reference ? p.reference : p.modality) = to;
    if (before[i] != p) history.record(std::move(before), "move pair " + std::to_string(i + 1));
}

void Landmarking::setTarget(std::size_t i, bool target) {
    if (i >= pairs.size()) throw std::out_of_range("no landmark pair " + std::to_string(i + 1));
    std::vector<LandmarkPair> before = pairs;
    pairs[i].target = target;
    if (before[i] != pairs[i]) history.record(std::move(before), (target ? "target pair " : "untarget pair ") + std::to_string(i + 1));
}

void Landmarking::clearPairs() {
    if (pairs.empty()) return;
    std::vector<LandmarkPair> before;
    std::swap(before, pairs);
    pendingReference.reset();
    history.record(std::move(before), "clear the pairs");
}

void Landmarking::beginEdit(std::vector<LandmarkPair> before) { editStart_ = std::move(before); }

void Landmarking::endEdit(std::string what) {
    if (editStart_ && *editStart_ != pairs) history.record(std::move(*editStart_), std::move(what));
    editStart_.reset();
}

namespace {

std::string modalityName(const fusion::Scene& scene, std::size_t i) {
    const ModalityRef m = modalityAt(scene, i);
    return m.plane ? scene.planes[m.index].name : scene.volumes[m.index].name;
}

}  // namespace

namespace {

void loadPairsOf(Landmarking& landmarks, const fusion::Scene& scene, const std::string& name) {
    landmarks.pairs.clear();
    for (const fusion::SceneLandmark& l : scene.landmarks)
        if (l.modality == name) landmarks.pairs.push_back({l.phase, l.reference, l.moving, l.target});
}

}  // namespace

void loadLandmarks(Landmarking& landmarks, const fusion::Scene& scene) {
    if (scene.landmarks.empty()) return;
    const std::optional<std::size_t> m = findModality(scene, scene.landmarks.front().modality);
    if (!m) return;
    landmarks.modality = *m;
    loadPairsOf(landmarks, scene, scene.landmarks.front().modality);
}

void selectLandmarkModality(Landmarking& landmarks, fusion::Scene& scene, std::size_t m) {
    if (m == landmarks.modality) return;
    storeLandmarks(landmarks, scene);
    landmarks.modality = m;
    landmarks.pairs.clear();
    if (m > 0 && m < modalityCount(scene)) loadPairsOf(landmarks, scene, modalityName(scene, m));
    landmarks.history.clear();
    landmarks.fitted.reset();
}

void storeLandmarks(const Landmarking& landmarks, fusion::Scene& scene) {
    if (landmarks.modality == 0 || landmarks.modality >= modalityCount(scene)) return;
    const std::string name = modalityName(scene, landmarks.modality);
    std::erase_if(scene.landmarks, [&](const fusion::SceneLandmark& l) { return l.modality == name; });
    for (const LandmarkPair& p : landmarks.pairs) scene.landmarks.push_back({name, p.phase, p.reference, p.modality, p.target});
}

}  // namespace phasecast::app
