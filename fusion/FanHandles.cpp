#include "fusion/FanHandles.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

namespace {
constexpr double Pi = 3.14159265358979323846;

// The unit direction (in mm on the image: x along columns, y along rows) at `degrees` from +v.
dvec2 direction(double degrees) { return {std::sin(degrees * Pi / 180.0), std::cos(degrees * Pi / 180.0)}; }

dvec2 pixelAt(dvec2 apex, double degrees, double mm, dvec2 pixelSizeMm) { return apex + direction(degrees) * mm / pixelSizeMm; }
}  // namespace

const char* fanHandleName(FanHandle handle) {
    switch (handle) {
    case FanHandle::Apex: return "apex";
    case FanHandle::LeftEdge: return "left";
    case FanHandle::RightEdge: return "right";
    case FanHandle::Near: return "near";
    case FanHandle::Far: return "far";
    }
    return "?";
}

dvec2 fanApex(const Sector& fan, ivec2 imageSize) {
    return fan.apexPixel.x < 0.0 ? dvec2(0.5 * (imageSize.x - 1), 0.0) : fan.apexPixel;
}

double leftEdgeDegrees(const Sector& fan) { return fan.tiltDegrees - fan.halfAngleDegrees; }
double rightEdgeDegrees(const Sector& fan) { return fan.tiltDegrees + fan.halfAngleDegrees; }

double handleFarMm(const Sector& fan, ivec2 imageSize, dvec2 pixelSizeMm) {
    // Along the axis, the distance to the image's bottom or side edge, whichever comes first.
    const dvec2 apex = fanApex(fan, imageSize);
    const dvec2 d = direction(fan.tiltDegrees) / pixelSizeMm;  // pixels per mm along the axis
    double inside = 1e9;
    if (d.y > 1e-12) inside = std::min(inside, (imageSize.y - 1 - apex.y) / d.y);
    if (d.x > 1e-12) inside = std::min(inside, (imageSize.x - 1 - apex.x) / d.x);
    if (d.x < -1e-12) inside = std::min(inside, -apex.x / d.x);
    inside = std::max(inside, 1.0);
    return std::min(fan.farMm, inside);
}

std::array<dvec2, FanHandleCount> fanHandlePixels(const Sector& fan, ivec2 imageSize, dvec2 pixelSizeMm) {
    const dvec2 apex = fanApex(fan, imageSize);
    const double far = handleFarMm(fan, imageSize, pixelSizeMm);
    return {apex,
            pixelAt(apex, leftEdgeDegrees(fan), 0.8 * far, pixelSizeMm),
            pixelAt(apex, rightEdgeDegrees(fan), 0.8 * far, pixelSizeMm),
            pixelAt(apex, fan.tiltDegrees, fan.nearMm, pixelSizeMm),
            pixelAt(apex, fan.tiltDegrees, far, pixelSizeMm)};
}

Sector movedFanHandle(const Sector& fan, FanHandle handle, dvec2 to, ivec2 imageSize, dvec2 pixelSizeMm) {
    Sector out = fan;
    out.apexPixel = fanApex(fan, imageSize);
    const dvec2 mm = (to - out.apexPixel) * pixelSizeMm;
    const double r = glm::length(mm);
    const double angle = std::atan2(mm.x, mm.y) * 180.0 / Pi;  // from +v towards +u
    double left = leftEdgeDegrees(fan), right = rightEdgeDegrees(fan);
    switch (handle) {
    case FanHandle::Apex: out.apexPixel = to; return out;
    case FanHandle::LeftEdge:
        if (r == 0.0) return out;
        left = std::clamp(angle, right - 180.0, right - 1.0);
        break;
    case FanHandle::RightEdge:
        if (r == 0.0) return out;
        right = std::clamp(angle, left + 1.0, left + 180.0);
        break;
    case FanHandle::Near: out.nearMm = std::clamp(r, 0.0, std::max(0.0, out.farMm - 1.0)); return out;
    case FanHandle::Far: out.farMm = std::max(r, out.nearMm + 1.0); return out;
    }
    out.tiltDegrees = 0.5 * (left + right);
    out.halfAngleDegrees = 0.5 * (right - left);
    return out;
}

}  // namespace phasecast::fusion
