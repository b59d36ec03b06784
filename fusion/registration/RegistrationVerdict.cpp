#include "fusion/registration/RegistrationVerdict.h"

#include <cstdio>

namespace phasecast::fusion {

std::string RegistrationVerdict::summary(double translationMm, double rotationDegrees, const VerdictOptions& o) const {
    if (!poor()) return "good";
    std::string text = "poor:";
    char buffer[160];
    const auto add = [&](const char* reason) {
        text += text.size() > 5 ? "; " : " ";
        text += reason;
    };
    if (hitBounds) add("hit the search bounds");
    if (beyondCaptureRange) {
        std::snprintf(buffer, sizeof buffer, "moved %.1f mm / %.1f deg (capture range %.0f mm / %.0f deg)", translationMm,
                      rotationDegrees, o.captureMm, o.captureDegrees);
        add(buffer);
    }
    if (metricTooLow) {
        std::snprintf(buffer, sizeof buffer, "metric below %.3f: the images do not match", o.minimumMetric);
        add(buffer);
    }
    if (lostOverlap) add("the moving image left the MR");
    if (landmarksWorse && landmarks.treBeforeMm && landmarks.treAfterMm) {
        std::snprintf(buffer, sizeof buffer, "landmark TRE grew %.1f -> %.1f mm", *landmarks.treBeforeMm, *landmarks.treAfterMm);
        add(buffer);
    }
    return text;
}

void judgeLandmarks(RegistrationVerdict& verdict, const LandmarkCheck& check, const dmat4& start, const dmat4& result,
                    const VerdictOptions& o) {
    const auto worse = [&](const std::optional<double>& before, const std::optional<double>& after) {
        return before && after && *after - *before > o.landmarkGrowthMm && *after > o.landmarkFloorMm;
    };
    if (!check.fit.a.empty()) {
        verdict.landmarks.freBeforeMm = registrationErrorMm(start, check.fit);
        verdict.landmarks.freAfterMm = registrationErrorMm(result, check.fit);
    }
    if (!check.targets.a.empty()) {
        verdict.landmarks.treBeforeMm = registrationErrorMm(start, check.targets);
        verdict.landmarks.treAfterMm = registrationErrorMm(result, check.targets);
    }
    // Only held-out targets judge: fit pairs may be the rough start the registration refines.
    verdict.landmarksWorse = worse(verdict.landmarks.treBeforeMm, verdict.landmarks.treAfterMm);
}

}  // namespace phasecast::fusion
