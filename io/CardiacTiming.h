// Cardiac phases from the times a file stores: the start time of each frame of a cine (DICOM
// Frame Time / Frame Time Vector, a video's frame rate) or the trigger time of each phase of a
// gated series (DICOM Trigger Time). Pure functions, shared by the DICOM and video readers.
#pragma once

#include <vector>

namespace phasecast::io {

// Start times (ms, from the first frame) of n frames that each last frameTimeMs.
std::vector<double> evenFrameStarts(int frameCount, double frameTimeMs);

// Start times (ms) from a DICOM Frame Time Vector (0018,1065): entry k is the time from frame
// k-1 to frame k, the first entry is 0 (a non-zero first entry is treated as 0).
std::vector<double> frameStartsFromVector(const std::vector<double>& frameTimeVectorMs);

// Phases of a cine's frames. A cine covers what it covers:
//  - with a known R-R interval (heartRateBpm > 0), phase = (t / R-R) mod 1: a cine longer than
//    one beat wraps, a shorter one covers only part of the cycle;
//  - otherwise the cine is taken as exactly one cycle: phase = t / (t_last + mean frame time).
// Every phase lies in [0,1).
std::vector<double> cinePhases(const std::vector<double>& frameStartsMs, double heartRateBpm);

// The cycle (ms) cinePhases() takes the frames against: 60000 / heartRateBpm when given, else
// the cine's own length t_last + mean frame time (an assumption: the file does not say that the
// cine is one beat); 0 for fewer than two frames without a heart rate.
double cineCycleMs(const std::vector<double>& frameStartsMs, double heartRateBpm);

// The R-R interval (ms) of a gated series: the Nominal Interval (0018,1062) when given, else
// 60000 / Heart Rate (0018,1088), else estimated from the trigger times as the last one plus the
// mean step between them (the phases are assumed to sample one cycle evenly). 0 when it cannot
// be told (a single trigger time without either tag).
double rrIntervalMs(const std::vector<double>& sortedTriggerTimesMs, double nominalIntervalMs, double heartRateBpm);

// phase = (trigger / R-R) mod 1 for each trigger time (all 0 when rrMs is 0).
std::vector<double> triggerPhases(const std::vector<double>& triggerTimesMs, double rrMs);

}  // namespace phasecast::io
