// The fan's handles (fusion/FanHandles): where they are on a known fan, what dragging each does
// to the sector, and that the tilted sector's mask follows its two edges.
#include "fusion/FanHandles.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phasecast;
using namespace phasecast::fusion;

namespace {
const ivec2 Size{101, 81};
const dvec2 Pixel{0.5, 0.25};  // mm per pixel: columns 0.5 mm, rows 0.25 mm

Sector knownFan() {
    Sector f;
    f.apexPixel = {50.0, 0.0};
    f.halfAngleDegrees = 30.0;
    f.nearMm = 2.0;
    f.farMm = 16.0;
    return f;
}

// Pixel at `degrees` from +v, `mm` from the apex.
dvec2 along(dvec2 apex, double degrees, double mm) {
    const double a = glm::radians(degrees);
    return apex + dvec2(std::sin(a), std::cos(a)) * mm / Pixel;
}
}  // namespace

TEST(FanHandles, HandlesSitOnTheApexTheEdgesAndTheRadii) {
    const auto h = fanHandlePixels(knownFan(), Size, Pixel);
    const dvec2 apex(50.0, 0.0);
    EXPECT_EQ(h[int(FanHandle::Apex)], apex);
    EXPECT_NEAR(glm::length(h[int(FanHandle::LeftEdge)] - along(apex, -30.0, 0.8 * 16.0)), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(h[int(FanHandle::RightEdge)] - along(apex, 30.0, 0.8 * 16.0)), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(h[int(FanHandle::Near)] - dvec2(50.0, 8.0)), 0.0, 1e-9);  // 2 mm down at 0.25 mm per row
    EXPECT_NEAR(glm::length(h[int(FanHandle::Far)] - dvec2(50.0, 64.0)), 0.0, 1e-9);
    // An unbounded fan's far handle is where its axis leaves the image (the last row).
    Sector open = knownFan();
    open.farMm = 1e9;
    EXPECT_NEAR(fanHandlePixels(open, Size, Pixel)[int(FanHandle::Far)].y, 80.0, 1e-9);
}

TEST(FanHandles, DraggingEachHandleEditsItsPartOfTheSector) {
    const Sector f = knownFan();
    const dvec2 apex(50.0, 0.0);
    EXPECT_EQ(movedFanHandle(f, FanHandle::Apex, {40.0, 3.0}, Size, Pixel).apexPixel, dvec2(40.0, 3.0));
    // The right edge to 40 degrees: the left stays at -30, so the fan is 70 wide, its axis at +5.
    const Sector right = movedFanHandle(f, FanHandle::RightEdge, along(apex, 40.0, 9.0), Size, Pixel);
    EXPECT_NEAR(right.halfAngleDegrees, 35.0, 1e-9);
    EXPECT_NEAR(right.tiltDegrees, 5.0, 1e-9);
    EXPECT_NEAR(rightEdgeDegrees(right), 40.0, 1e-9);
    EXPECT_NEAR(leftEdgeDegrees(right), -30.0, 1e-9);
    // The left edge to -10: 20 wide about +10.
    const Sector left = movedFanHandle(f, FanHandle::LeftEdge, along(apex, -10.0, 5.0), Size, Pixel);
    EXPECT_NEAR(leftEdgeDegrees(left), -10.0, 1e-9);
    EXPECT_NEAR(rightEdgeDegrees(left), 30.0, 1e-9);
    // An edge dragged past the other stays a degree short of it.
    EXPECT_NEAR(leftEdgeDegrees(movedFanHandle(f, FanHandle::LeftEdge, along(apex, 50.0, 5.0), Size, Pixel)), 29.0, 1e-9);
    // Radii: the distance of the pixel from the apex, in mm; near stays below far.
    EXPECT_NEAR(movedFanHandle(f, FanHandle::Near, along(apex, 12.0, 4.5), Size, Pixel).nearMm, 4.5, 1e-9);
    EXPECT_NEAR(movedFanHandle(f, FanHandle::Far, along(apex, -3.0, 12.0), Size, Pixel).farMm, 12.0, 1e-9);
    EXPECT_NEAR(movedFanHandle(f, FanHandle::Near, along(apex, 0.0, 30.0), Size, Pixel).nearMm, 15.0, 1e-9);
    // A default apex becomes explicit.
    Sector centred = f;
    centred.apexPixel = {-1.0, 0.0};
    EXPECT_EQ(movedFanHandle(centred, FanHandle::Far, {50.0, 40.0}, Size, Pixel).apexPixel, dvec2(50.0, 0.0));
}

TEST(FanHandles, ATiltedFanContainsWhatLiesBetweenItsEdges) {
    Sector f = knownFan();
    f.farMm = 1e9;
    f.nearMm = 0.0;
    f = movedFanHandle(f, FanHandle::RightEdge, along({50.0, 0.0}, 50.0, 8.0), Size, Pixel);  // edges -30 and +50
    PlanePose pose;
    pose.size = Size;
    pose.pixelSizeMm = Pixel;
    const auto inside = [&](double degrees) {
        const dvec2 p = along({50.0, 0.0}, degrees, 6.0);
        return f.contains(pose, p.x, p.y);
    };
    EXPECT_TRUE(inside(-29.0));
    EXPECT_TRUE(inside(0.0));
    EXPECT_TRUE(inside(49.0));
    EXPECT_FALSE(inside(-31.0));
    EXPECT_FALSE(inside(51.0));
}
