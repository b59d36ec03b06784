// Turns wall time into a cardiac phase phi in [0,1): from a heart rate in bpm or from a list
// of ECG R-peak times. One clock drives every modality of a scene.
// Live time is apart from playback: R peaks (from a live ECG's QRS detector) and trigger messages
// arrive as events, and phaseAt(timestamp) gives the phase of a moment of live time, such as a
// live frame's own timestamp (fusion/ecg/LiveBeats.h says how it predicts between beats). The
// offline clock (setRPeaks, advance, phase) is unaffected by live events.
#pragma once

#include "fusion/ecg/LiveBeats.h"

#include <vector>

namespace phasecast::fusion {

class PhaseClock {
public:
    explicit PhaseClock(double bpm = 60.0);

    void setHeartRate(double bpm);            // throws std::invalid_argument unless in (0, 400]
    double heartRate() const { return bpm_; }
    // R-peak times in seconds, ascending; the phase runs linearly between consecutive peaks
    // and the clock loops over them. An empty list returns to the fixed heart rate.
    void setRPeaks(std::vector<double> seconds);
    const std::vector<double>& rPeaks() const { return rPeaks_; }

    void play() { playing_ = true; }
    void pause() { playing_ = false; }
    void toggle() { playing_ = !playing_; }
    bool playing() const { return playing_; }
    void setSpeed(double speed) { speed_ = speed; }
    double speed() const { return speed_; }
    void setLoop(bool loop) { loop_ = loop; }
    bool loop() const { return loop_; }

    // Advances by dt seconds of wall time (scaled by speed) when playing.
    void advance(double dtSeconds);
    // Jumps by one of n equal phase steps (the reference modality's frame count), snapping.
    void step(int direction, int phaseCount);
    // Jumps to the next (or previous) frame of a modality with these frame phases, in phase
    // order: uneven phases (trigger times, timestamps) are walked frame by frame too.
    void stepFrames(int direction, const std::vector<double>& framePhases);
    // Sets the phase directly (scrubbing); wraps into [0,1).
    void scrub(double phase);

    // Live beats, ascending in live time (seconds, the time base of the frame timestamps). An R
    // peak and a trigger are the same kind of event, counted apart; one at less than 200 ms after
    // the newest beat is refused as the same beat (returns false).
    bool addRPeak(double seconds);
    bool addTrigger(double seconds);
    long liveRPeakCount() const { return liveRPeaks_; }
    long triggerCount() const { return triggers_; }
    long refusedBeatCount() const { return live_.refused(); }
    void clearLive();
    bool hasLiveBeats() const { return !live_.empty(); }
    // The phase of a moment of live time: against the last beat before it, over the predicted RR.
    // Without live beats, the set heart rate runs from timestamp 0.
    double phaseAt(double timestampSeconds) const;
    // The heart rate the live beats predict at that moment (the set rate without them).
    double liveHeartRate(double timestampSeconds) const;

    double phase() const;            // phi in [0,1)
    double cycleTime() const { return time_; }  // seconds of heart time since start
    int cycle() const;               // completed cycles

private:
    double bpm_ = 60.0;
    double speed_ = 1.0;
    bool playing_ = false;
    bool loop_ = true;
    double time_ = 0.0;  // heart time, seconds
    std::vector<double> rPeaks_;
    LiveBeats live_;
    long liveRPeaks_ = 0;
    long triggers_ = 0;
    double periodSeconds() const;
};

}  // namespace phasecast::fusion
