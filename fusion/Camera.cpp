#include "fusion/Camera.h"

#include <cmath>

namespace phasecast::fusion {

const char* anatomicalViewName(AnatomicalView view) {
    switch (view) {
    case AnatomicalView::Anterior: return "anterior";
    case AnatomicalView::Posterior: return "posterior";
    case AnatomicalView::Left: return "left";
    case AnatomicalView::Right: return "right";
    case AnatomicalView::Superior: return "superior";
    case AnatomicalView::Inferior: return "inferior";
    }
    return "?";
}

dmat4 Camera::viewFromWorld() const { return glm::lookAt(eye, target, up); }

dmat4 Camera::clipFromView(double aspect) const {
    const double d = std::max(distance(), 1e-3);
    return glm::perspective(glm::radians(fovYDegrees), aspect, d * 1e-3, d * 100.0);
}

dmat4 Camera::worldFromClip(double aspect) const {
    return glm::inverse(clipFromView(aspect) * viewFromWorld());
}

RayBasis Camera::rayBasis(double aspect) const {
    const dvec3 forward = glm::normalize(target - eye);
    const dvec3 right = glm::normalize(glm::cross(forward, up));
    const dvec3 trueUp = glm::cross(right, forward);
    const double tanHalf = std::tan(glm::radians(fovYDegrees) * 0.5);
    return {eye, forward, right * tanHalf * aspect, trueUp * tanHalf};
}

void Camera::orbit(double azimuthDegrees, double elevationDegrees) {
    const dvec3 u = glm::normalize(up);
    dvec3 offset = eye - target;
    offset = dvec3(glm::rotate(dmat4(1.0), glm::radians(-azimuthDegrees), u) * dvec4(offset, 0.0));
    const dvec3 right = glm::normalize(glm::cross(-offset, u));
    const dmat4 pitch = glm::rotate(dmat4(1.0), glm::radians(elevationDegrees), right);
    const dvec3 pitched = dvec3(pitch * dvec4(offset, 0.0));
    // Keep away from the poles, where `up` and the view direction would coincide.
    if (std::abs(glm::dot(glm::normalize(pitched), u)) < 0.995) offset = pitched;
    eye = target + offset;
}

void Camera::zoom(double factor) {
    if (!(factor > 0.0)) return;
    eye = target + (eye - target) / factor;
}

void Camera::pan(double dxFraction, double dyFraction) {
    const dvec3 forward = glm::normalize(target - eye);
    const dvec3 right = glm::normalize(glm::cross(forward, up));
    const dvec3 trueUp = glm::cross(right, forward);
    const double h = 2.0 * distance() * std::tan(glm::radians(fovYDegrees) * 0.5);
    const dvec3 shift = (-dxFraction * right + dyFraction * trueUp) * h;
    eye += shift;
    target += shift;
}

Camera Camera::standardView(AnatomicalView view, const dvec3& lo, const dvec3& hi, double fovYDegrees) {
    // LPS: +x left, +y posterior, +z superior. A view "from the anterior" looks along +y.
    dvec3 from(0.0), up(0.0, 0.0, 1.0);
    switch (view) {
    case AnatomicalView::Anterior: from = {0, -1, 0}; break;
    case AnatomicalView::Posterior: from = {0, 1, 0}; break;
    case AnatomicalView::Left: from = {1, 0, 0}; break;
    case AnatomicalView::Right: from = {-1, 0, 0}; break;
    case AnatomicalView::Superior: from = {0, 0, 1}; up = {0, -1, 0}; break;
    case AnatomicalView::Inferior: from = {0, 0, -1}; up = {0, -1, 0}; break;
    }
    Camera c;
    c.fovYDegrees = fovYDegrees;
    c.target = 0.5 * (lo + hi);
    const double radius = 0.5 * glm::length(hi - lo);
    const double dist = radius / std::sin(glm::radians(fovYDegrees) * 0.5) * 1.05;
    c.eye = c.target + from * dist;
    c.up = up;
    return c;
}

}  // namespace phasecast::fusion
