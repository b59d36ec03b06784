// R peaks detected live in an ECG that arrives as SENSOR messages (fusion::QrsDetector, a
// streaming Pan-Tompkins). The sample rate is taken from the first two messages' timestamps and
// sample counts; a block's samples follow its timestamp one sample period apart. The peaks are
// in the sender's time base: what a phase clock (fusion::PhaseClock::addRPeak) takes.
#pragma once

#include "fusion/ecg/QrsDetector.h"
#include "io/igtl/LiveMessage.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace phasecast::io {

class LiveEcg {
public:
    explicit LiveEcg(std::string device = "ECG") : device_(std::move(device)) {}

    // Takes a SENSOR message of the ECG device (others are ignored). Returns the R peaks
    // detected because of it (seconds, ascending).
    std::vector<double> add(const LiveMessage& message);

    const std::vector<double>& peaks() const { return peaks_; }
    double sampleRateHz() const { return rateHz_; }
    // ", ECG 12 R peaks (74 bpm)" for a status line; empty before the first peak.
    std::string describe() const;

private:
    std::vector<double> push(double t, const std::vector<double>& values);

    std::string device_;
    std::unique_ptr<fusion::QrsDetector> qrs_;
    double rateHz_ = 0.0;
    std::vector<std::pair<double, std::vector<double>>> early_;  // before the rate is known
    std::vector<double> peaks_;
};

}  // namespace phasecast::io
