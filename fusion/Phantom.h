// The built-in demo: a procedural beating-heart phantom (left ventricle with myocardium and
// blood pool, a right ventricle, a torso), contracting over one cardiac cycle. Seeded noise,
// so that every run produces the same voxels.
#pragma once

#include "fusion/VolumeSequence.h"

#include <cstdint>
#include <functional>

namespace phasecast::fusion {

struct PhantomOptions {
    int size = 64;            // voxels along each axis
    int phases = 20;          // frames over one cycle
    double fieldOfViewMm = 160.0;
    double noise = 0.02;      // relative amplitude of the seeded noise
    std::uint32_t seed = 7;
};

// Relative contraction in [0,1] at phase phi: 0 at end-diastole (phi = 0), 1 at end-systole.
double phantomContraction(double phi);
// Phase of end-systole in the phantom's cycle.
constexpr double PhantomEndSystole = 0.35;

// Intensity of the phantom at a world point (mm, LPS) and phase, in [0,1] before noise.
double phantomIntensity(const dvec3& world, double phi);

// Builds the phantom as a uint16 sequence; progress(done, total) is called per frame.
VolumeSequence makeHeartPhantom(const PhantomOptions& options,
                                const std::function<void(int, int)>& progress = {});

}  // namespace phasecast::fusion
