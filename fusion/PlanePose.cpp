#include "fusion/PlanePose.h"

#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

dmat4 PlanePose::worldFromPixel() const {
    dmat4 m(1.0);
    m[0] = dvec4(uAxis * pixelSizeMm.x, 0.0);
    m[1] = dvec4(vAxis * pixelSizeMm.y, 0.0);
    m[2] = dvec4(normal() * pixelSizeMm.x, 0.0);
    m[3] = dvec4(origin, 1.0);
    return m;
}

dvec3 PlanePose::pixelCentre(int i, int j) const {
    return origin + uAxis * (pixelSizeMm.x * i) + vAxis * (pixelSizeMm.y * j);
}

PlanePose PlanePose::translated(const dvec3& offsetMm) const {
    PlanePose p = *this;
    p.origin += offsetMm;
    return p;
}

void PlanePose::validate() const {
    const auto finite = [](const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
    if (!finite(origin) || !finite(uAxis) || !finite(vAxis)) throw std::invalid_argument("pose: not finite");
    if (std::abs(glm::length(uAxis) - 1.0) > 1e-6 || std::abs(glm::length(vAxis) - 1.0) > 1e-6)
        throw std::invalid_argument("pose: uAxis and vAxis must be unit vectors");
    if (std::abs(glm::dot(uAxis, vAxis)) > 1e-6) throw std::invalid_argument("pose: uAxis and vAxis must be orthogonal");
    if (!(pixelSizeMm.x > 0.0 && pixelSizeMm.y > 0.0)) throw std::invalid_argument("pose: pixel size must be positive");
    if (size.x < 1 || size.y < 1 || size.x > 8192 || size.y > 8192)
        throw std::invalid_argument("pose: width and height must be 1 to 8192 pixels");
}

}  // namespace phasecast::fusion
