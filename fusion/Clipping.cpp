#include "fusion/Clipping.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

bool LayerClipping::any() const {
    return cropBox.enabled || std::any_of(planes.begin(), planes.end(), [](const ClipPlane& p) { return p.enabled; });
}

ClipSet clipSet(const std::vector<ClipPlane>& planes, const CropBox& box, std::size_t maxPlanes) {
    ClipSet s;
    for (const auto& c : planes) {
        if (!c.enabled || s.planes.size() >= maxPlanes) continue;
        const dvec3 n = glm::normalize(c.normal);
        s.planes.emplace_back(n, -glm::dot(n, c.point));
    }
    s.crop = box.enabled;
    s.lo = box.lo;
    s.hi = box.hi;
    return s;
}

void ClipSet::clipInterval(const dvec3& o, const dvec3& d, double& t0, double& t1) const {
    for (const auto& c : planes) {
        const double s = glm::dot(dvec3(c), o) + c.w, r = glm::dot(dvec3(c), d);
        if (std::abs(r) < 1e-12) {
            if (s < 0.0) t1 = -1e30;
        } else if (r > 0.0) {
            t0 = std::max(t0, -s / r);
        } else {
            t1 = std::min(t1, -s / r);
        }
    }
    if (crop) {
        const dvec3 inv = 1.0 / d;
        const dvec3 a = (lo - o) * inv, b = (hi - o) * inv;
        const dvec3 l = glm::min(a, b), h = glm::max(a, b);
        t0 = std::max({t0, l.x, l.y, l.z});
        t1 = std::min({t1, h.x, h.y, h.z});
    }
}

bool ClipSet::survives(const dvec3& x) const {
    for (const auto& c : planes)
        if (glm::dot(dvec3(c), x) + c.w < 0.0) return false;
    if (crop && (glm::any(glm::lessThan(x, lo)) || glm::any(glm::greaterThan(x, hi)))) return false;
    return true;
}

}  // namespace phasecast::fusion
