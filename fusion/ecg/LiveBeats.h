// The beats of a live heart: R-peak times as they arrive (from the QRS detector of a live ECG or
// from explicit trigger messages), and the cardiac phase of any moment of live time from them.
//
// phaseAt(t): the time since the last beat at or before t, divided by the length of that beat.
// - A beat whose end is known (a later R peak has arrived: a frame older than the newest peak)
//   has its true length, as between the peaks of an offline list. If that length is close to a
//   multiple m >= 2 of the predicted RR (a beat the detector missed), it counts as m equal beats.
// - The newest beat, still running, has the predicted RR: the median of the last (up to 8) RR
//   intervals, which one missed (2 RR) or extra (two halves) beat does not move.
// - Past the predicted RR with no new R peak, the heart is taken to go on beating at the
//   predicted rate: the phase wraps (a flywheel), and the next R peak sets it back to 0. Holding
//   the last phase instead would freeze the MR through every missed beat.
// - Before the first beat, or with fewer than two beats, the set heart rate gives the RR.
// - With no beats at all, the set heart rate runs from timestamp 0.
// An event not after the newest one by at least the refractory period (200 ms, a rate above
// 300 bpm) is refused: the same beat reported twice (an R peak and a trigger, a repeated message).
// Memory stays bounded: only the newest MaxBeats beats are kept.
// Not thread-safe: the owner (the render loop, draining its network rings) serialises calls.
#pragma once

#include <cstddef>
#include <deque>

namespace phasecast::fusion {

class LiveBeats {
public:
    static constexpr double RefractorySeconds = 0.2;
    static constexpr std::size_t MaxBeats = 1 << 16;
    static constexpr std::size_t PredictionBeats = 8;

    // Adds a beat at `seconds`; false (and counted in refused()) when it is not at least the
    // refractory period after the newest beat, or not finite.
    bool add(double seconds);
    void clear();

    bool empty() const { return beats_.empty(); }
    std::size_t size() const { return beats_.size(); }
    double newest() const { return beats_.back(); }  // only when !empty()
    long refused() const { return refused_; }

    // The predicted RR (seconds) of the beat running at `seconds`: the median of the RR intervals
    // that ended at or before the last beat at or before it; `fallbackRR` with fewer than two.
    double predictedRR(double seconds, double fallbackRR) const;
    // The cardiac phase in [0, 1) at `seconds` (see the header comment); `fallbackRR` is the
    // period of the set heart rate.
    double phaseAt(double seconds, double fallbackRR) const;

private:
    std::deque<double> beats_;  // ascending, refractory apart
    long refused_ = 0;
    double medianRR(std::size_t lastBeat, double fallbackRR) const;
};

}  // namespace phasecast::fusion
