#include "fusion/ecg/LiveBeats.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace phasecast::fusion {

namespace {
// The fraction of x in [0, 1), kept below 1 where rounding would make it 1.
double fractionOf(double x) {
    const double f = x - std::floor(x);
    return std::clamp(f, 0.0, std::nextafter(1.0, 0.0));
}
}  // namespace

bool LiveBeats::add(double seconds) {
    if (!std::isfinite(seconds) || (!beats_.empty() && seconds < beats_.back() + RefractorySeconds)) {
        ++refused_;
        return false;
    }
    beats_.push_back(seconds);
    if (beats_.size() > MaxBeats) beats_.pop_front();
    return true;
}

void LiveBeats::clear() {
    beats_.clear();
    refused_ = 0;
}

// The median of the RR intervals ending at beats lastBeat-7 .. lastBeat: a median, not a mean,
// so that one missed beat (an interval of 2 RR) or one extra beat (two short ones) among the
// recent intervals leaves the prediction where the regular beats put it.
double LiveBeats::medianRR(std::size_t lastBeat, double fallbackRR) const {
    if (lastBeat == 0 || lastBeat >= beats_.size()) return fallbackRR;
    const std::size_t first = lastBeat >= PredictionBeats ? lastBeat - PredictionBeats + 1 : 1;
    std::vector<double> rr;
    rr.reserve(PredictionBeats);
    for (std::size_t j = first; j <= lastBeat; ++j) rr.push_back(beats_[j] - beats_[j - 1]);
    const std::size_t half = rr.size() / 2;
    std::nth_element(rr.begin(), rr.begin() + long(half), rr.end());
    if (rr.size() % 2 == 1) return rr[half];
    const double upper = rr[half];
    return 0.5 * (upper + *std::max_element(rr.begin(), rr.begin() + long(half)));
}

double LiveBeats::predictedRR(double seconds, double fallbackRR) const {
    if (beats_.size() < 2) return fallbackRR;
    const auto after = std::upper_bound(beats_.begin(), beats_.end(), seconds);
    if (after == beats_.begin()) return medianRR(std::min(beats_.size() - 1, PredictionBeats), fallbackRR);
    return medianRR(std::size_t(after - beats_.begin()) - 1, fallbackRR);
}

double LiveBeats::phaseAt(double seconds, double fallbackRR) const {
    if (beats_.empty()) return fractionOf(seconds / fallbackRR);
    const auto after = std::upper_bound(beats_.begin(), beats_.end(), seconds);
    if (after == beats_.begin()) {
        // Before the first beat: counted back from it at the rate of the first beats.
        return fractionOf((seconds - beats_.front()) / predictedRR(seconds, fallbackRR));
    }
    const std::size_t k = std::size_t(after - beats_.begin()) - 1;
    const double elapsed = seconds - beats_[k];
    if (k + 1 < beats_.size()) {
        // A finished beat: its true length, split into m beats where it spans m predicted RRs
        // (the local RR is the median of the intervals up to and including this one).
        const double length = beats_[k + 1] - beats_[k];
        const double local = medianRR(k + 1, fallbackRR);
        const double m = std::max(1.0, std::round(length / local));
        return fractionOf(elapsed / (length / m));
    }
    return fractionOf(elapsed / medianRR(k, fallbackRR));
}

}  // namespace phasecast::fusion
