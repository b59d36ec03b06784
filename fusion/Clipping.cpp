#include "fusion/Clipping.h"

#include "fusion/SceneFrame.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

ClipPlane clipAlongPlane(const Scene& scene, std::size_t planeLayer, double phase, const dvec3& eye) {
    Scene only = scene;  // layers share their data: a cheap copy
    only.volumes.clear();
    for (std::size_t i = 0; i < only.planes.size(); ++i) only.planes[i].visible = i == planeLayer;
    const SceneFrame frame = frameAt(only, phase);
    if (frame.planes.empty()) throw std::invalid_argument("no ultrasound plane " + std::to_string(planeLayer) + " with images");
    const dmat4& worldFromTexture = frame.planes[0].worldFromTexture;
    ClipPlane c;
    c.point = transformPoint(worldFromTexture, dvec3(0.5));
    c.normal = glm::normalize(glm::cross(dvec3(worldFromTexture[0]), dvec3(worldFromTexture[1])));
    if (glm::dot(eye - c.point, c.normal) > 0.0) c.normal = -c.normal;
    return c;
}

}  // namespace phasecast::fusion
