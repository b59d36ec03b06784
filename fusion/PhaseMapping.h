// Maps a cardiac phase phi to the frames of one modality from its frame phases, whatever
// its frame count: the nearest frame, or the two frames around phi and a blend weight.
// Phases are cyclic: the frame after the last is the first of the next beat.
#pragma once

#include <cstddef>
#include <vector>

namespace phasecast::fusion {

struct FrameBlend {
    std::size_t a = 0;   // frame at or before phi
    std::size_t b = 0;   // frame after phi
    double weight = 0.0; // 0 -> a, 1 -> b
};

// Index of the frame whose phase is nearest to phi (cyclic distance; ties go to the earlier).
std::size_t nearestFrame(const std::vector<double>& framePhases, double phi);
// The two frames around phi and the weight of the second.
FrameBlend blendFrames(const std::vector<double>& framePhases, double phi);

}  // namespace phasecast::fusion
