#include "fusion/PhaseClock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

PhaseClock::PhaseClock(double bpm) { setHeartRate(bpm); }

void PhaseClock::setHeartRate(double bpm) {
    if (!(bpm > 0.0 && bpm <= 400.0)) throw std::invalid_argument("heart rate: expected 0 < bpm <= 400");
    // Keep the beat and phase: a new rate changes only how fast the phase moves from now on.
    const double phi = phase();
    const int beat = cycle();
    bpm_ = bpm;
    if (rPeaks_.empty()) time_ = (beat + phi) * periodSeconds();
}

void PhaseClock::setRPeaks(std::vector<double> seconds) {
    if (seconds.size() == 1) throw std::invalid_argument("R peaks: at least two peaks make a cycle");
    for (std::size_t i = 1; i < seconds.size(); ++i)
        if (!(seconds[i] > seconds[i - 1])) throw std::invalid_argument("R peaks: times must ascend");
    rPeaks_ = std::move(seconds);
    time_ = 0.0;
}

double PhaseClock::periodSeconds() const { return 60.0 / bpm_; }

void PhaseClock::advance(double dtSeconds) {
    if (!playing_) return;
    time_ += dtSeconds * speed_;
    if (time_ < 0.0) time_ = 0.0;
    if (!loop_) {
        // Without looping, playback stops at the end of the first cycle.
        const double end = rPeaks_.empty() ? periodSeconds() : rPeaks_.back() - rPeaks_.front();
        if (time_ >= end) {
            time_ = end * (1.0 - 1e-9);  // the last instant of the beat, not the next beat
            playing_ = false;
        }
    }
}

void PhaseClock::step(int direction, int phaseCount) {
    if (phaseCount < 1) return;
    const double phi = phase();
    int k = int(std::floor(phi * phaseCount + 0.5)) % phaseCount;
    k = ((k + direction) % phaseCount + phaseCount) % phaseCount;
    scrub(double(k) / double(phaseCount));
}

namespace {
struct Beat { long long index; double phase; };
}

// Heart time -> (beat index counted from the start, phase within that beat).
static Beat locate(double time, double bpm, const std::vector<double>& peaks) {
    if (peaks.empty()) {
        const double period = 60.0 / bpm;
        const double beats = time / period;
        double index = std::floor(beats + 1e-12);
        return {(long long)index, std::clamp(beats - index, 0.0, std::nextafter(1.0, 0.0))};
    }
    const double first = peaks.front(), span = peaks.back() - first;
    const long long n = (long long)peaks.size() - 1;
    const double loops = std::floor(time / span);
    const double local = first + (time - loops * span);
    long long i = (long long)(std::upper_bound(peaks.begin(), peaks.end(), local) - peaks.begin()) - 1;
    i = std::clamp(i, 0LL, n - 1);
    const double phase = (local - peaks[i]) / (peaks[i + 1] - peaks[i]);
    return {(long long)loops * n + i, std::clamp(phase, 0.0, std::nextafter(1.0, 0.0))};
}

void PhaseClock::stepFrames(int direction, const std::vector<double>& framePhases) {
    if (framePhases.empty()) return;
    std::vector<double> sorted = framePhases;
    std::sort(sorted.begin(), sorted.end());
    // The frame shown now: the nearest phase (cyclic), then its neighbour in phase order.
    const double phi = phase();
    std::size_t k = 0;
    double best = 2.0;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        double d = std::abs(sorted[i] - phi);
        d = std::min(d, 1.0 - d);
        if (d < best - 1e-12) {
            best = d;
            k = i;
        }
    }
    const long n = long(sorted.size());
    const long next = ((long(k) + direction) % n + n) % n;
    scrub(sorted[std::size_t(next)]);
}

void PhaseClock::scrub(double phase) {
    phase -= std::floor(phase);
    const Beat beat = locate(time_, bpm_, rPeaks_);
    if (rPeaks_.empty()) {
        time_ = (double(beat.index) + phase) * periodSeconds();
    } else {
        const long long n = (long long)rPeaks_.size() - 1;
        const long long loops = beat.index / n, i = beat.index % n;
        const double span = rPeaks_.back() - rPeaks_.front();
        time_ = double(loops) * span + (rPeaks_[i] - rPeaks_.front()) + phase * (rPeaks_[i + 1] - rPeaks_[i]);
    }
}

bool PhaseClock::addRPeak(double seconds) {
    const bool added = live_.add(seconds);
    liveRPeaks_ += added ? 1 : 0;
    return added;
}

bool PhaseClock::addTrigger(double seconds) {
    const bool added = live_.add(seconds);
    triggers_ += added ? 1 : 0;
    return added;
}

void PhaseClock::clearLive() {
    live_.clear();
    liveRPeaks_ = 0;
    triggers_ = 0;
}

double PhaseClock::phaseAt(double timestampSeconds) const { return live_.phaseAt(timestampSeconds, periodSeconds()); }

double PhaseClock::liveHeartRate(double timestampSeconds) const {
    return 60.0 / live_.predictedRR(timestampSeconds, periodSeconds());
}

int PhaseClock::cycle() const { return int(locate(time_, bpm_, rPeaks_).index); }

double PhaseClock::phase() const { return locate(time_, bpm_, rPeaks_).phase; }

}  // namespace phasecast::fusion
