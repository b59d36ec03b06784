#include "io/FramePhases.h"

#include "io/CardiacTiming.h"
#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/TextFields.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace phasecast::io {

namespace {
double wrap(double phase) {
    double p = phase - std::floor(phase);
    if (!(p >= 0.0 && p < 1.0)) p = 0.0;  // rounding up to 1.0, or NaN
    return p;
}
}  // namespace

std::vector<double> phasesFromHeartRate(const std::vector<double>& t, double bpm) {
    if (!(bpm > 0.0 && std::isfinite(bpm))) throw std::invalid_argument("heart rate must be positive");
    std::vector<double> out;
    const double t0 = t.empty() ? 0.0 : t.front();
    for (double x : t) out.push_back(wrap((x - t0) * bpm / 60.0));
    return out;
}

std::vector<double> phasesFromRPeaks(const std::vector<double>& t, const std::vector<double>& r) {
    if (r.size() < 2) throw std::invalid_argument("at least two R peaks are needed");
    for (std::size_t i = 1; i < r.size(); ++i)
        if (!(r[i] > r[i - 1])) throw std::invalid_argument("R peaks must be strictly ascending");
    std::vector<double> out;
    for (double x : t) {
        // The RR interval containing x, or the nearest one at either end.
        std::size_t k = std::size_t(std::upper_bound(r.begin(), r.end(), x) - r.begin());
        k = std::clamp<std::size_t>(k, 1, r.size() - 1);
        const double start = r[k - 1], length = r[k] - r[k - 1];
        out.push_back(wrap((x - start) / length));
    }
    return out;
}

bool assignFramePhases(fusion::VolumeSequence& seq, const std::vector<double>& times, double bpm,
                       const std::vector<double>& rPeaks) {
    if (times.size() != seq.frameCount()) return false;
    if (rPeaks.size() >= 2) {
        seq.framePhases = phasesFromRPeaks(times, rPeaks);
        seq.cycleMs = 1000.0 * (rPeaks.back() - rPeaks.front()) / double(rPeaks.size() - 1);
    } else if (bpm > 0.0) {
        seq.framePhases = phasesFromHeartRate(times, bpm);
        seq.cycleMs = 60000.0 / bpm;
    } else {
        return false;
    }
    seq.phaseSource = fusion::PhaseSource::Timestamps;
    seq.cycleAssumed = false;
    return true;
}

void assignCinePhases(fusion::VolumeSequence& seq, const std::vector<double>& frameStartsMs, double heartRateBpm) {
    seq.framePhases = cinePhases(frameStartsMs, heartRateBpm);
    seq.phaseSource = fusion::PhaseSource::FileTiming;
    seq.cycleMs = cineCycleMs(frameStartsMs, heartRateBpm);
    seq.cycleAssumed = !(heartRateBpm > 0.0);
}

void assignGatedPhases(fusion::VolumeSequence& seq, const std::vector<double>& sortedTriggerTimesMs, double rrMs) {
    seq.framePhases = triggerPhases(sortedTriggerTimesMs, rrMs);
    seq.phaseSource = fusion::PhaseSource::TriggerTime;
    const std::size_t n = sortedTriggerTimesMs.size();
    seq.frameTimeMs = n > 1 ? (sortedTriggerTimesMs.back() - sortedTriggerTimesMs.front()) / double(n - 1) : 0.0;
    seq.cycleMs = rrMs;
    seq.cycleAssumed = false;
}

std::vector<double> readRPeakTimes(const std::filesystem::path& file) {
    requireRegularFile(file);
    std::ifstream in(file);
    if (!in) throw InputError(file, "", "cannot open");
    std::string text, line;
    while (std::getline(in, line)) {
        if (text.size() > 10000000) throw InputError(file, "", "too long for an R-peak list");
        text += line.substr(0, line.find('#')) + "\n";
    }
    const auto peaks = parseNumbers(text, file, "R peaks");
    if (peaks.size() < 2) throw InputError(file, "R peaks", "at least two R-peak times are needed");
    for (std::size_t i = 1; i < peaks.size(); ++i)
        if (!(peaks[i] > peaks[i - 1])) throw InputError(file, "R peaks", "times must be strictly ascending (entry " + std::to_string(i + 1) + ")");
    return peaks;
}

}  // namespace phasecast::io
