// Cardiac phases of frames from their acquisition times: with a heart rate (phase advances
// bpm / 60 cycles per second from the first frame, which is taken as phase 0) or with a list of
// R-peak times (phase 0 at each R peak, linear to the next; before the first and after the
// last peak the nearest RR interval is extended). Without either, phases stay evenly spaced.
#pragma once

#include "fusion/VolumeSequence.h"

#include <filesystem>
#include <vector>

namespace phasecast::io {

std::vector<double> phasesFromHeartRate(const std::vector<double>& timesSeconds, double heartRateBpm);
std::vector<double> phasesFromRPeaks(const std::vector<double>& timesSeconds, const std::vector<double>& rPeakSeconds);

// Sets sequence.framePhases and phaseSource (Timestamps) from the times when a heart rate
// (> 0) or at least two R peaks are given, and the cycle they are fractions of (60000 / bpm, or
// the mean R-R interval); else leaves them as they are. Returns whether times were used. Throws
// std::invalid_argument for a non-positive heart rate or unsorted peaks.
bool assignFramePhases(fusion::VolumeSequence& sequence, const std::vector<double>& timesSeconds,
                       double heartRateBpm, const std::vector<double>& rPeakSeconds);

// A cine's phases from its frames' start times (ms; io/CardiacTiming.h cinePhases, the cine rule),
// phaseSource FileTiming, and its cycle (cineCycleMs): stated with a heart rate (R-R = 60000 /
// heartRateBpm, > 0), else the clip's own length, marked as assumed (cycleAssumed).
void assignCinePhases(fusion::VolumeSequence& sequence, const std::vector<double>& frameStartsMs, double heartRateBpm);

// A gated series' phases: its (sorted) trigger times over the R-R interval rrMs (> 0:
// io/CardiacTiming.h rrIntervalMs), the frame time their mean step, and the cycle that R-R
// (stated, not assumed: the trigger times sample one cycle).
void assignGatedPhases(fusion::VolumeSequence& sequence, const std::vector<double>& sortedTriggerTimesMs, double rrMs);

// An R-peak list file: times in seconds, ascending, separated by spaces, commas or lines;
// '#' starts a comment. Throws InputError.
std::vector<double> readRPeakTimes(const std::filesystem::path& file);

}  // namespace phasecast::io
