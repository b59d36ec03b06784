#include "fusion/PhaseMapping.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

namespace {
double cyclicDistance(double a, double b) {
    double d = std::abs(a - b);
    d -= std::floor(d);
    return std::min(d, 1.0 - d);
}
}  // namespace

std::size_t nearestFrame(const std::vector<double>& framePhases, double phi) {
    std::size_t best = 0;
    double bestD = 2.0;
    for (std::size_t k = 0; k < framePhases.size(); ++k) {
        const double d = cyclicDistance(framePhases[k], phi);
        if (d < bestD - 1e-12) {
            bestD = d;
            best = k;
        }
    }
    return best;
}

FrameBlend blendFrames(const std::vector<double>& framePhases, double phi) {
    const std::size_t n = framePhases.size();
    if (n <= 1) return {0, 0, 0.0};
    phi -= std::floor(phi);
    // Frames need not be sorted by phase; find the last frame at or before phi (cyclically).
    std::size_t a = 0;
    double bestBefore = 2.0;
    for (std::size_t k = 0; k < n; ++k) {
        double d = phi - framePhases[k];
        d -= std::floor(d);  // how far phi lies after frame k, in [0,1)
        if (d < bestBefore) {
            bestBefore = d;
            a = k;
        }
    }
    std::size_t b = a;
    double bestAfter = 2.0;
    for (std::size_t k = 0; k < n; ++k) {
        if (k == a) continue;
        double d = framePhases[k] - framePhases[a];
        d -= std::floor(d);
        if (d == 0.0) d = 1.0;
        if (d < bestAfter) {
            bestAfter = d;
            b = k;
        }
    }
    const double w = bestAfter > 0.0 ? std::clamp(bestBefore / bestAfter, 0.0, 1.0) : 0.0;
    return {a, b, w};
}

}  // namespace phasecast::fusion
