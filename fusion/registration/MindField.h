// The MR's MIND-SSC descriptors computed once per pyramid level of a volume registration, on a
// lattice aligned with the moving grid at the level's start pose (the grid's own lattice,
// extended by a margin), then trilinearly interpolated at the moving samples for each candidate
// pose. Recomputing the descriptors of the resliced MR at every evaluation (what
// mindSscSimilarity does, and what planes still do) costs 12 box filters of the whole grid per
// evaluation; this costs one 12-channel look-up per sample. The descriptors are not re-oriented
// with the pose: a rotation of a few degrees from the level's start changes them little, and
// each level starts a new lattice at its start (as DeedsSSC and other descriptor registrations do).
#pragma once

#include "fusion/registration/RegistrationSamples.h"

#include <cstdint>
#include <vector>

namespace phasecast::fusion {

class MindField {
public:
    MindField(const FixedVolume& fixed, const MovingGrid& grid, const dmat4& start, double marginMm);
    // 1 - the mean absolute difference of the descriptors over the grid's samples flagged in
    // `counted` that land inside the lattice's valid part (0 when none); `overlap` gets the share
    // of the flagged samples counted.
    double similarity(const MovingGrid& grid, const std::vector<float>& usDescriptors, int channels,
                      const std::vector<std::uint8_t>& counted, const dmat4& referenceFromModality, double* overlap) const;
    int channels() const { return channels_; }

private:
    ivec3 dims_{0};
    int channels_ = 0;
    dmat4 latticeFromWorld_{1.0};
    std::vector<float> descriptors_;
    std::vector<std::uint8_t> valid_;
};

}  // namespace phasecast::fusion
