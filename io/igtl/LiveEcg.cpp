#include "io/igtl/LiveEcg.h"

#include <cmath>

namespace phasecast::io {

std::vector<double> LiveEcg::add(const LiveMessage& m) {
    const auto* s = std::get_if<LiveSensor>(&m.content);
    if (!s || m.device != device_ || s->values.empty()) return {};
    if (qrs_) return push(m.timestampSeconds, s->values);
    early_.push_back({m.timestampSeconds, s->values});
    if (early_.size() < 2) return {};
    const double dt = early_[1].first - early_[0].first;
    const double rate = dt > 0.0 ? double(early_[0].second.size()) / dt : 0.0;
    // The detector's range; a rate out of it (two blocks at one time) waits for the next pair.
    if (!(rate >= 50.0 && rate <= 10000.0)) {
        early_.erase(early_.begin());
        return {};
    }
    rateHz_ = std::round(rate);
    qrs_ = std::make_unique<fusion::QrsDetector>(rateHz_);
    std::vector<double> found;
    for (const auto& [t, values] : early_)
        for (double p : push(t, values)) found.push_back(p);
    early_.clear();
    return found;
}

std::vector<double> LiveEcg::push(double t, const std::vector<double>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) qrs_->push(t + double(i) / rateHz_, float(values[i]));
    std::vector<double> found = qrs_->takeRPeaks();
    peaks_.insert(peaks_.end(), found.begin(), found.end());
    return found;
}

std::string LiveEcg::describe() const {
    if (peaks_.empty()) return {};
    std::string out = ", ECG " + std::to_string(peaks_.size()) + " R peaks";
    if (peaks_.size() >= 2) out += " (" + std::to_string(int(std::lround(60.0 / (peaks_.back() - peaks_[peaks_.size() - 2])))) + " bpm)";
    return out;
}

}  // namespace phasecast::io
