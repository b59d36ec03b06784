// Filters on dense sample grids (x fastest) for the registration's Gaussian pyramids and the
// ultrasound's support mask: separable Gaussian smoothing, normalised within a mask so that the
// black outside a sweep does not bleed into its border, and binary box erosion and dilation.
#pragma once

#include "fusion/Math.h"

#include <cstdint>
#include <vector>

namespace phasecast::fusion {

// In place: Gaussian smoothing with standard deviation sigma[axis] in samples (0: that axis is
// left alone), truncated at 3 sigma, with clamped edges. With a mask (one flag per sample,
// non-empty), the result is smooth(v * mask) / smooth(mask): the mean of the masked neighbours
// only; samples with no masked neighbour keep 0.
void gaussianSmooth(std::vector<float>& values, ivec3 dims, dvec3 sigma, const std::vector<std::uint8_t>& mask = {});

// Binary erosion / dilation by a box of half widths `radius` (samples). Erosion treats
// everything beyond the grid as outside (a sweep that touches the grid's face is eroded there)
// unless `faceIsOutside` is false (the erosion of a closing, which must not eat the faces).
std::vector<std::uint8_t> erodeMask(const std::vector<std::uint8_t>& mask, ivec3 dims, ivec3 radius, bool faceIsOutside = true);
std::vector<std::uint8_t> dilateMask(const std::vector<std::uint8_t>& mask, ivec3 dims, ivec3 radius);

}  // namespace phasecast::fusion
