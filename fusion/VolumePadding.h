// The padding of a volume: one exact value that fills most of its grid where nothing was
// scanned (outside a 3D ultrasound sector, stored as 0, which a resampled oblique grid adds at
// its corners). The default windows (percentiles) look at the signal only: a sector that fills
// 5 % of its grid would otherwise be windowed by its zeros (washed out).
#pragma once

#include "fusion/VolumeSequence.h"

#include <optional>
#include <vector>

namespace phasecast::fusion {

// The exact minimum value of `frame` where it holds more than half of the frame's voxels (and
// not all of them), else none. Judged on a strided sample of at most about 200k voxels, the
// same for every caller, so that they agree on it. MR has none: noise covers the air, and its
// minimum is held by a handful of voxels (ACDC: at most 0.14 %; the 2D cine MR's 0 by 43 %).
std::optional<double> paddingValue(const VolumeSequence& sequence, std::size_t frame = 0);

// The finite values of `frame` at a stride that takes at most about maxSamples of them, less
// those equal to paddingValue(): what the percentiles of a default window are taken over.
std::vector<double> signalSamples(const VolumeSequence& sequence, std::size_t frame, std::size_t maxSamples);

}  // namespace phasecast::fusion
