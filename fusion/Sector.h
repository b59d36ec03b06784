// The scan sector (fan) of a 2D ultrasound image: what a plane layer keeps (PlaneLayer::fan) and
// the simulator cuts, apart from the simulator so that the scene needs only this.
#pragma once

#include "fusion/PlanePose.h"

namespace phasecast::fusion {

// A fan: rays from the apex (the probe face centre) at the middle of the top edge, within
// +-halfAngle of the image's v direction, between nearMm and farMm from the apex.
struct Sector {
    bool enabled = true;
    double halfAngleDegrees = 40.0;
    double nearMm = 0.0;
    double farMm = 1e9;  // clipped by the image anyway
    // The fan's axis from the image's downward direction, towards +u (the fan's two edges are at
    // tilt - halfAngle and tilt + halfAngle): a probe image need not be symmetric.
    double tiltDegrees = 0.0;
    // Apex in pixel coordinates; x < 0 means the middle of the top edge.
    dvec2 apexPixel{-1.0, 0.0};

    bool contains(const PlanePose& pose, double i, double j) const;
    bool operator==(const Sector&) const = default;
};

}  // namespace phasecast::fusion
