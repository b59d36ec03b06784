// The padding of a volume: one exact value that fills most of its grid where nothing was
// scanned (outside a 3D ultrasound sector, stored as 0, which a resampled oblique grid adds at
// its corners), and the part of the grid that carries signal. The default windows (percentiles)
// and the default camera look at the signal only: a sector that fills 5 % of its grid would
// otherwise be windowed by its zeros (washed out) and framed by its empty box (small).
#pragma once

#include "fusion/VolumeSequence.h"

#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace phasecast::fusion {

// The exact minimum value of `frame` where it holds more than half of the frame's voxels (and
// not all of them), else none. Judged on a strided sample of at most about 200k voxels, the
// same for every caller, so that the windows and the camera agree on it. MR has none: noise
// covers the air, and its minimum is held by a handful of voxels (ACDC: at most 0.14 %; the 2D
// cine MR's 0 by 43 %).
std::optional<double> paddingValue(const VolumeSequence& sequence, std::size_t frame = 0);

// The finite values of `frame` at a stride that takes at most about maxSamples of them, less
// those equal to paddingValue(): what the percentiles of a default window are taken over.
std::vector<double> signalSamples(const VolumeSequence& sequence, std::size_t frame, std::size_t maxSamples);

// World bounds (voxel edges, in the grid's own world: no registration) of the voxels of `frame`
// that are not padding; the grid's whole bounds where it has no padding.
std::pair<dvec3, dvec3> occupiedWorldBounds(const VolumeSequence& sequence, std::size_t frame = 0);

// The bounds of a sequence's signal over the cycle: the union of occupiedWorldBounds() over its
// frames on the host (content that moves from frame to frame stays in view), where frame 0 has
// padding; else none (its grid is its data). Computed once per sequence and kept while the
// sequence lives, since the slice views fit it at every frame: a sequence read progressively
// (apps/ProgressiveLoad: `render` asks when its first frames are in, before it drops any) has
// the bounds of the frames it had then. None, too, where frame 0's host copy has gone before.
std::optional<std::pair<dvec3, dvec3>> signalBounds(const std::shared_ptr<const VolumeSequence>& sequence);

}  // namespace phasecast::fusion
