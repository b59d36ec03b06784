#include "io/CardiacTiming.h"

#include <cmath>

namespace phasecast::io {

namespace {
// t mod period in [0,1) of a period, safe against rounding up to exactly 1.
double cyclic(double t, double period) {
    double p = t / period;
    p -= std::floor(p);
    return (p >= 1.0 || !std::isfinite(p)) ? 0.0 : p;
}
}  // namespace

std::vector<double> evenFrameStarts(int frameCount, double frameTimeMs) {
    std::vector<double> starts(frameCount > 0 ? std::size_t(frameCount) : 0);
    for (std::size_t k = 0; k < starts.size(); ++k) starts[k] = double(k) * frameTimeMs;
    return starts;
}

std::vector<double> frameStartsFromVector(const std::vector<double>& frameTimeVectorMs) {
    std::vector<double> starts(frameTimeVectorMs.size());
    double t = 0.0;
    for (std::size_t k = 0; k < starts.size(); ++k) {
        if (k > 0) t += frameTimeVectorMs[k];
        starts[k] = t;
    }
    return starts;
}

double cineCycleMs(const std::vector<double>& frameStartsMs, double heartRateBpm) {
    if (heartRateBpm > 0.0) return 60000.0 / heartRateBpm;
    const std::size_t n = frameStartsMs.size();
    if (n < 2) return 0.0;
    const double span = frameStartsMs[n - 1] - frameStartsMs[0];
    return span + span / double(n - 1);
}

std::vector<double> cinePhases(const std::vector<double>& frameStartsMs, double heartRateBpm) {
    const std::size_t n = frameStartsMs.size();
    std::vector<double> phases(n, 0.0);
    const double cycle = cineCycleMs(frameStartsMs, heartRateBpm);
    for (std::size_t k = 0; k < n; ++k)
        phases[k] = cycle > 0.0 ? cyclic(frameStartsMs[k] - frameStartsMs[0], cycle) : double(k) / double(n);
    return phases;
}

double rrIntervalMs(const std::vector<double>& sortedTriggerTimesMs, double nominalIntervalMs, double heartRateBpm) {
    if (nominalIntervalMs > 0.0) return nominalIntervalMs;
    if (heartRateBpm > 0.0) return 60000.0 / heartRateBpm;
    const std::size_t n = sortedTriggerTimesMs.size();
    if (n < 2) return 0.0;
    const double step = (sortedTriggerTimesMs[n - 1] - sortedTriggerTimesMs[0]) / double(n - 1);
    return step > 0.0 ? sortedTriggerTimesMs[n - 1] + step : 0.0;
}

std::vector<double> triggerPhases(const std::vector<double>& triggerTimesMs, double rrMs) {
    std::vector<double> phases(triggerTimesMs.size(), 0.0);
    if (rrMs > 0.0)
        for (std::size_t k = 0; k < phases.size(); ++k) phases[k] = cyclic(triggerTimesMs[k], rrMs);
    return phases;
}

}  // namespace phasecast::io
