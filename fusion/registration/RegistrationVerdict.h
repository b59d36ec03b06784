// The verdict on one registration result, so that a bad result is never applied silently: the
// metric before and after, the motion, whether the optimiser ended on its search bounds or
// moved farther than the measured capture range, whether the images still overlap, and, where
// the scene has landmark pairs, their errors before and after (fit pairs: FRE; targets: TRE).
// Any of these makes the result poor; `phasecast register` and the viewer refuse to apply a poor
// result unless the user accepts it, and a poor result never seeds the next key.
#pragma once

#include "fusion/Landmarks.h"
#include "fusion/Math.h"

#include <optional>
#include <string>
#include <vector>

namespace phasecast::fusion {

struct VerdictOptions {
    // Motion beyond this from the start is past the capture range measured in
    // docs/PERFORMANCE.md (starts up to 10 mm and 10 degrees off converge): not trusted.
    double captureMm = 15.0, captureDegrees = 15.0;
    // A parameter that ends within this share of its search bound hit the bound.
    double boundShare = 0.98;
    // The metric after must reach this (metric-specific; NaN: no floor).
    double minimumMetric = 0.0;
    // The share of the moving support that must still overlap the MR after.
    double minimumOverlap = 0.5;
    // Landmarks: poor when the targets' TRE grows by more than this and ends above
    // `landmarkFloorMm` (fit pairs are reported, not judged: they may be the rough start).
    double landmarkGrowthMm = 1.0, landmarkFloorMm = 2.0;
};

struct LandmarkErrors {
    std::optional<double> freBeforeMm, freAfterMm;  // RMS over the fit pairs
    std::optional<double> treBeforeMm, treAfterMm;  // RMS over the target pairs
};

struct RegistrationVerdict {
    bool hitBounds = false;
    bool beyondCaptureRange = false;
    bool metricTooLow = false;
    bool lostOverlap = false;
    bool landmarksWorse = false;
    LandmarkErrors landmarks;
    bool poor() const { return hitBounds || beyondCaptureRange || metricTooLow || lostOverlap || landmarksWorse; }
    // "good", or the reasons, e.g. "poor: hit the search bounds; moved 22.1 mm (capture range 15 mm)".
    std::string summary(double translationMm, double rotationDegrees, const VerdictOptions& options) const;
};

// The landmark pairs of one layer: a = reference (MR) points, b = moving-modality points.
struct LandmarkCheck {
    LandmarkPairs fit, targets;
    bool empty() const { return fit.a.empty() && targets.a.empty(); }
};

// Fills verdict.landmarks from the start and result poses (referenceFromModality) and sets
// landmarksWorse.
void judgeLandmarks(RegistrationVerdict& verdict, const LandmarkCheck& check, const dmat4& start, const dmat4& result,
                    const VerdictOptions& options);

}  // namespace phasecast::fusion
