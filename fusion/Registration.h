// A registration from a modality's own world to the reference (MR) world: one transform for
// all phases, or one per phase, interpolated between phases (rotation by slerp, translation
// and the remaining linear part linearly), cyclically over the heart beat.
#pragma once

#include "fusion/Math.h"

#include <vector>

namespace phasecast::fusion {

struct Registration {
    std::vector<double> phases;             // ascending phases in [0,1) of the keys
    std::vector<dmat4> referenceFromModality;  // one per phase; empty = identity
    bool operator==(const Registration&) const = default;

    bool isIdentity() const { return referenceFromModality.empty(); }
    dmat4 at(double phi) const;
    // Throws std::invalid_argument when sizes differ, phases are unordered or a matrix is
    // not an invertible affine.
    void validate() const;
};

// Interpolates between two affine transforms: the rotation of their polar decomposition by
// slerp, the stretch and the translation linearly.
dmat4 interpolateAffine(const dmat4& a, const dmat4& b, double w);

}  // namespace phasecast::fusion
