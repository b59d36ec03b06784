// A streaming QRS (R-peak) detector after Pan & Tompkins, "A real-time QRS detection algorithm",
// IEEE TBME 32(3), 1985: band-pass 5-15 Hz, five-point derivative, squaring, 150 ms moving-window
// integration; peaks of the integrated signal classified by adaptive signal and noise levels, a
// 200 ms refractory period, a slope test against T waves within 360 ms, halved thresholds for an
// irregular rhythm, and a search-back for a beat missed when no QRS came within 166 % of the
// recent RR average. Each detected beat is placed at the R peak itself: the largest deflection of
// the raw signal from its local baseline near the detection, so that the phase clock counts from
// the R wave and not from the filters' delay. Samples go in one at a time or in blocks; beats come
// out in ascending time, at most latencySeconds() after their R peak (a search-back beat later).
// A peak clearly over the threshold is reported as soon as the integrated signal has fallen 20 %
// from its top, rather than at the end of the refractory period: on record 100 a beat comes out
// 0.18 s after its R peak (median; 0.2 s at most), against 0.42 s stated as the bound.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace phasecast::fusion {

class QrsDetector {
public:
    // Throws std::invalid_argument unless 50 <= sampleRateHz <= 10000.
    explicit QrsDetector(double sampleRateHz);

    // One sample taken at `timeSeconds` (ascending). A non-finite sample (a WFDB invalid sample,
    // a lead off) repeats the last good one.
    void push(double timeSeconds, float millivolts);
    // A block of consecutive samples, the first at `firstSampleSeconds`, then one per sample period.
    void push(double firstSampleSeconds, std::span<const float> millivolts);

    // R-peak times (seconds, in the time base of push) detected since the last call, ascending.
    std::vector<double> takeRPeaks();

    // How long after its R peak a beat is reported at most (the filters' delay, the integration
    // window and the 200 ms in which a larger peak may still replace a peak not clearly a QRS).
    // Beats of the first 2 s (the learning phase) come at its end, search-back beats up to
    // 166 % of an RR interval after the beat before them.
    double latencySeconds() const;

    double sampleRateHz() const { return rate_; }
    long beatCount() const;        // beats reported in all
    long searchBackCount() const;  // of which found by search-back

private:
    struct Impl;
    double rate_;
    struct ImplDeleter { void operator()(Impl*) const; };
    std::unique_ptr<Impl, ImplDeleter> impl_;
};

}  // namespace phasecast::fusion
