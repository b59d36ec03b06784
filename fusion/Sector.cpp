#include "fusion/Sector.h"

#include <cmath>

namespace phasecast::fusion {

bool Sector::contains(const PlanePose& pose, double i, double j) const {
    if (!enabled) return true;
    const dvec2 apex = apexPixel.x < 0.0 ? dvec2(0.5 * (pose.size.x - 1), 0.0) : apexPixel;
    const dvec2 mm((i - apex.x) * pose.pixelSizeMm.x, (j - apex.y) * pose.pixelSizeMm.y);
    const double r = glm::length(mm);
    if (r < nearMm || r > farMm) return false;
    if (r == 0.0) return true;
    // Angle from the beam's central direction (+v, down the image, turned by the tilt towards +u).
    double angle = std::atan2(mm.x, mm.y) * 180.0 / 3.14159265358979323846 - tiltDegrees;
    angle -= 360.0 * std::floor((angle + 180.0) / 360.0);  // into [-180, 180)
    return std::abs(angle) <= halfAngleDegrees;
}

}  // namespace phasecast::fusion
