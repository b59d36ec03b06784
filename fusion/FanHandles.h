// The handles that edit an ultrasound plane's scan sector (fan) in the plane view: the apex, the
// two straight edges (each its own angle: dragging one moves the fan's axis, fusion::Sector's
// tilt, as well as its width) and the near and far radii on the fan's axis. Image pixel
// coordinates (column, row; pixel centres at integers) and the image's pixel size in mm, as
// Sector::contains takes them. Pure math: the viewer maps view pixels to image pixels.
#pragma once

#include "fusion/SimulatedUltrasound.h"

#include <array>

namespace phasecast::fusion {

enum class FanHandle { Apex, LeftEdge, RightEdge, Near, Far };
constexpr int FanHandleCount = 5;
const char* fanHandleName(FanHandle handle);  // "apex", "left", "right", "near", "far"

// The apex in pixels (the default apex, x < 0, is the middle of the top edge).
dvec2 fanApex(const Sector& fan, ivec2 imageSize);
// The edges' angles in degrees from the image's downward direction, towards +u (columns):
// tilt - halfAngle and tilt + halfAngle.
double leftEdgeDegrees(const Sector& fan);
double rightEdgeDegrees(const Sector& fan);
// The far radius the handles use: farMm, or where the axis leaves the image when the fan is
// unbounded (farMm beyond the image).
double handleFarMm(const Sector& fan, ivec2 imageSize, dvec2 pixelSizeMm);

// Where each handle is, indexed by FanHandle: the apex; each edge at 80 % of the far radius;
// near and far on the axis.
std::array<dvec2, FanHandleCount> fanHandlePixels(const Sector& fan, ivec2 imageSize, dvec2 pixelSizeMm);

// The fan with `handle` dragged to image pixel `to`: the apex moves there; an edge turns to the
// direction of `to` from the apex (the other edge stays; the edges stay at least 1 degree apart
// and the half angle at most 90); near and far become the distance of `to` from the apex (near
// stays below far). The apex is made explicit.
Sector movedFanHandle(const Sector& fan, FanHandle handle, dvec2 to, ivec2 imageSize, dvec2 pixelSizeMm);

}  // namespace phasecast::fusion
