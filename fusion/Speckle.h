// Seeded multiplicative speckle for simulated ultrasound: Rayleigh-distributed amplitudes of
// mean 1 (fully developed speckle), smoothed by a box filter so that grains have a physical size.
// Seeded by a hash, not by <random>, whose distributions differ between standard libraries.
#pragma once

#include "fusion/Math.h"

#include <cstdint>
#include <vector>

namespace phasecast::fusion {

// One factor per voxel of a grid (x fastest), mean 1; `radius` is the box half-width per axis
// in voxels (0 = white speckle). The same seed and dims give the same field.
std::vector<float> speckleField(const ivec3& dims, const ivec3& radius, std::uint32_t seed);

// The box half-width in voxels for grains of about `grainMm` on a grid of `spacingMm`.
int speckleRadius(double grainMm, double spacingMm);

}  // namespace phasecast::fusion
