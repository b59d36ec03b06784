// Accuracy trials with a known answer: an ultrasound plane simulated from one MR frame at a
// known pose (fusion/SimulatedUltrasound, with speckle), registered back to that frame from
// seeded random starts up to a given translation and rotation away. Shared by the tests (a
// seeded subset) and `phasecast register-bench` (the full table in docs/PERFORMANCE.md).
#pragma once

#include "fusion/registration/IntensityRegistration.h"

#include <cstdint>
#include <vector>

namespace phasecast::fusion {

struct TrialOptions {
    int trials = 50;
    std::uint32_t seed = 1;
    double maxMm = 10.0, maxDegrees = 10.0;  // start offsets: |t| and angle uniform up to these
    double minMm = 0.0, minDegrees = 0.0;    // and at least these (capture-range sweeps)
    double toleranceMm = 1.0, toleranceDegrees = 1.0;
    IntensityRegistrationOptions registration;
};

struct TrialResult {
    double startMm = 0.0, startDegrees = 0.0;  // how far the start was (RMS over the sector, angle)
    double errorMm = 0.0, errorDegrees = 0.0;  // how far the result is from the truth
    double seconds = 0.0;
    int evaluations = 0;
    bool recovered = false;  // within both tolerances
};

// A plane through the centre of an MR volume that crosses its slices obliquely (so that both
// the fine in-plane grid and the coarse slice axis constrain it), with a 40-degree fan; about
// sizeMm across at pixelMm.
UltrasoundSimulation obliqueTrialPlane(const VolumeSequence& mr, double sizeMm = 96.0, double pixelMm = 1.0,
                                       std::uint32_t speckleSeed = 1);

// A random rigid offset about `centre`: translation of uniform length in [minMm, maxMm] along a
// uniform direction, rotation of uniform angle in [minDegrees, maxDegrees] about a uniform axis.
dmat4 randomRigidOffset(std::uint32_t seed, const dvec3& centre, const TrialOptions& options);

// Simulates `sim` from MR frame `frame` and runs options.trials registrations from offsets
// seeded options.seed, options.seed + 1, ...
std::vector<TrialResult> runSimulatedTrials(const VolumeSequence& mr, std::size_t frame,
                                            const UltrasoundSimulation& sim, const TrialOptions& options);

}  // namespace phasecast::fusion
