// The pose and pixel grid of a 2D image in the world: a simulated ultrasound plane's, a fan's
// (fusion/Sector.h), a registration trial's.
#pragma once

#include "fusion/Math.h"

namespace phasecast::fusion {

// Where a simulated image lies: pixel (i, j) is at origin + i * pixelSizeMm.x * uAxis +
// j * pixelSizeMm.y * vAxis in the world. Row j grows away from the probe (image "down").
struct PlanePose {
    dvec3 origin{0.0};         // world position of the centre of pixel (0, 0), mm
    dvec3 uAxis{1.0, 0.0, 0.0};  // unit, along image columns (i)
    dvec3 vAxis{0.0, 1.0, 0.0};  // unit, along image rows (j), orthogonal to uAxis
    dvec2 pixelSizeMm{0.5, 0.5};
    ivec2 size{256, 256};      // width x height in pixels

    dvec3 normal() const { return glm::normalize(glm::cross(uAxis, vAxis)); }
    // (i, j, k) -> world, k along the normal in units of one pixel width.
    dmat4 worldFromPixel() const;
    dvec3 pixelCentre(int i, int j) const;
    // The pose moved by a world offset in mm / by `mm` along its normal.
    PlanePose translated(const dvec3& offsetMm) const;
    PlanePose shiftedAlongNormal(double mm) const { return translated(normal() * mm); }
    // Throws std::invalid_argument unless the axes are unit, orthogonal and the sizes positive.
    void validate() const;
    bool operator==(const PlanePose&) const = default;
};

}  // namespace phasecast::fusion
