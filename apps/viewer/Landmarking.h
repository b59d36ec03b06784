// Landmark pairs placed by clicking: a point on the reference volume (the first opaque hit of
// the MR along the ray) and the same anatomy on the selected modality (its plane, or the first
// opaque hit of its volume), each pair at the reference frame nearest the current phase. The
// modality's point is kept in the modality's own world (through the inverse of its current
// registration), so that the fit gives referenceFromModality directly. Pairs marked as
// targets are held out of the fit and give the TRE.
#pragma once

#include "fusion/Landmarks.h"
#include "fusion/Scene.h"

#include <optional>
#include <string>
#include <vector>

namespace phasecast::app {

struct LandmarkPair {
    double phase = 0.0;
    dvec3 reference{0.0};  // reference world, mm
    dvec3 modality{0.0};   // the modality's own world, mm
    bool target = false;   // held out: counts for the TRE, not in the fit
};

struct Landmarking {
    enum class Mode { Off, Reference, Modality };
    Mode mode = Mode::Off;        // what the next click places
    std::size_t modality = 1;     // the modality being registered (volumes first, then planes)
    std::optional<dvec3> pendingReference;
    std::vector<LandmarkPair> pairs;
    bool pooled = true;           // one transform from every phase's pairs
    // The last fit: FRE of the fitted pairs, TRE of the targets (NaN without targets).
    std::optional<fusion::Registration> fitted;
    double freMm = 0.0, treMm = 0.0;
    std::string message;

    // Fits from the pairs; sets `fitted`, FRE, TRE, or `message` when there are too few.
    bool fit();
};

// Sessions keep the pairs in scene.landmarks (by modality name): the pairs of the first
// modality that has any become the editable ones (and that modality the selected one); saving
// replaces that modality's entries and keeps the others'.
void loadLandmarks(Landmarking& landmarks, const fusion::Scene& scene);
void storeLandmarks(const Landmarking& landmarks, fusion::Scene& scene);

}  // namespace phasecast::app
