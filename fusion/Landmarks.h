// Landmark registration: paired points picked in two modalities (MR <-> ultrasound) give the
// rigid (optionally similarity) transform that best aligns them in the least-squares sense
// (Umeyama's closed form, through Eigen), with the fiducial registration error (FRE) of the
// points used and the target registration error (TRE) of held-out points, both RMS in mm.
#pragma once

#include "fusion/Registration.h"

#include <string>
#include <vector>

namespace phasecast::fusion {

enum class LandmarkFit {
    Rigid,       // rotation + translation
    Similarity,  // rotation + translation + one isotropic scale
};

// Pairs of corresponding points: a[i] in frame A (normally the reference MR), b[i] in frame B
// (the ultrasound modality), both in mm.
struct LandmarkPairs {
    std::vector<dvec3> a;
    std::vector<dvec3> b;
};

struct LandmarkFitResult {
    dmat4 aFromB{1.0};   // maps B points onto A: a ~ aFromB * b
    double scale = 1.0;  // 1 for a rigid fit
    double freMm = 0.0;  // RMS distance between a[i] and aFromB * b[i] over the fitted pairs
    std::vector<double> residualsMm;  // per pair, same order
};

// Throws std::invalid_argument for fewer than 3 pairs, unequal counts, non-finite points, or
// points that are (nearly) collinear, where the rotation about their line is undetermined.
LandmarkFitResult fitLandmarks(const LandmarkPairs& pairs, LandmarkFit fit = LandmarkFit::Rigid);

// RMS distance |a[i] - aFromB * b[i]| in mm: the FRE of fitted pairs, the TRE of held-out ones.
double registrationErrorMm(const dmat4& aFromB, const LandmarkPairs& pairs);

// A landmark pair kept with a scene (its "landmarks"): picked at one phase on the reference and
// on the modality named `modality`, each point in its own world (mm, LPS). Targets are held out.
struct SceneLandmark {
    std::string modality;
    double phase = 0.0;
    dvec3 reference{0.0};
    dvec3 moving{0.0};
    bool target = false;
    bool operator==(const SceneLandmark&) const = default;
};

// Landmarks picked at one cardiac phase.
struct PhaseLandmarks {
    double phase = 0.0;  // in [0,1)
    LandmarkPairs pairs;
};

// A per-phase registration, referenceFromModality = aFromB of each phase's own fit (A is the
// reference). With `pooled`, all pairs of every phase give one transform for all phases.
// Phases must be distinct; they are sorted ascending.
Registration registrationFromLandmarks(std::vector<PhaseLandmarks> phases, LandmarkFit fit = LandmarkFit::Rigid,
                                       bool pooled = false);

}  // namespace phasecast::fusion
