// Fan detection (fusion/FanDetection): on the real echo, the detected sector keeps the scan and
// leaves out what is burnt into the picture — the text, the colour scale, the thumbnail and the
// ECG trace, at places read off the picture by eye (boxes below); on a simulated cine with a
// known fan, static text and a moving thin trace, the fitted apex, angle and depth are the truth.
#include "fusion/FanDetection.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <cstring>

using namespace phasecast;

namespace {

struct Box {
    const char* what;
    int x0, y0, x1, y1;
};

fusion::PlanePose poseOf(const fusion::VolumeSequence& s) {
    fusion::PlanePose pose;
    pose.size = ivec2(s.geometry.dims);
    pose.pixelSizeMm = dvec2(s.geometry.spacing);
    return pose;
}

}  // namespace

TEST(FanDetection, RealEchoFanExcludesBurntInTextAndTheEcgTrace) {
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    const fusion::VolumeSequence seq = io::readVolumeSequence(test::dataDir() / "us-2d-echo/US-PAL-8-10x-echo.dcm");
    const auto fan = fusion::detectFan(seq);
    ASSERT_TRUE(fan);
    const fusion::PlanePose pose = poseOf(seq);
    // What the scanner burnt in, in the 600 x 430 frame.
    const Box overlays[] = {
        {"text XMIT..PROC", 0, 0, 185, 75},   {"text ID..14HZ", 0, 110, 110, 245},
        {"colour scale", 540, 0, 599, 170},   {"thumbnail", 262, 0, 352, 58},
        {"ECG trace", 50, 362, 345, 400},
    };
    for (const Box& b : overlays) {
        int bright = 0, inFan = 0;
        for (int y = b.y0; y <= b.y1; ++y)
            for (int x = b.x0; x <= b.x1; ++x) {
                const std::size_t i = std::size_t(y) * 600 + x;
                bright += seq.value(0, i, 1) > 100.0;  // green channel: text is white, the ECG green
                inFan += fan->sector.contains(pose, x, y);
            }
        EXPECT_GT(bright, 40) << b.what << ": the box must hold the overlay";
        EXPECT_EQ(inFan, 0) << b.what << " lies in the detected fan";
    }
    // The scan is kept: the corners of the colour-Doppler box the scanner drew inside the fan,
    // the bright pericardium at the bottom and points near both sides of the fan.
    for (const dvec2 p : {dvec2(263, 104), dvec2(347, 104), dvec2(228, 295), dvec2(412, 282), dvec2(300, 318),
                          dvec2(150, 290), dvec2(470, 275)})
        EXPECT_TRUE(fan->sector.contains(pose, p.x, p.y)) << p.x << ", " << p.y;
    // The geometry: apex near the top centre, about 31 degrees each side, 16 cm deep (the label).
    EXPECT_NEAR(fan->sector.apexPixel.x, 305.0, 10.0);
    EXPECT_NEAR(fan->sector.apexPixel.y, 0.0, 15.0);
    EXPECT_NEAR(fan->sector.halfAngleDegrees, 31.0, 3.0);
    EXPECT_NEAR(fan->sector.farMm, 350.0, 15.0);  // in pixels: the echo has no spacing (1 mm/px)
}

TEST(FanDetection, SimulatedCineWithStaticTextAndAMovingTraceGivesTheTrueFan) {
    fusion::UltrasoundSimulation sim;
    sim.pose.size = {200, 160};
    sim.pose.pixelSizeMm = {0.5, 0.5};
    sim.sector.halfAngleDegrees = 35.0;
    sim.sector.apexPixel = {100.0, 5.0};
    sim.sector.nearMm = 8.0;
    sim.sector.farMm = 70.0;
    sim.valueLo = 0.0;
    sim.valueHi = 1.0;
    std::vector<double> phases;
    for (int k = 0; k < 8; ++k) phases.push_back(k / 8.0);
    fusion::VolumeSequence seq = fusion::simulatePlane([](const dvec3&, double) { return 0.5; }, phases, sim);
    // Burn in: a static white label top-left, and a one-pixel trace whose bump moves each frame,
    // 11 pixels below the fan (the real echo's ECG runs 15 pixels below its fan).
    for (std::size_t f = 0; f < seq.frameCount(); ++f) {
        auto frame = std::make_shared<std::vector<std::byte>>(*seq.frames[f]);
        for (int y = 5; y < 25; ++y)
            for (int x = 2; x < 40; ++x) (*frame)[std::size_t(y) * 200 + x] = std::byte(255);
        for (int x = 10; x < 190; ++x) (*frame)[std::size_t(156 + ((x / 10 + int(f)) % 2)) * 200 + x] = std::byte(200);
        seq.frames[f] = frame;
    }
    const auto fan = fusion::detectFan(seq);
    ASSERT_TRUE(fan);
    EXPECT_NEAR(fan->sector.apexPixel.x, 100.0, 2.0);
    EXPECT_NEAR(fan->sector.apexPixel.y, 5.0, 3.0);
    EXPECT_NEAR(fan->sector.halfAngleDegrees, 35.0, 1.5);
    EXPECT_NEAR(fan->tiltDegrees, 0.0, 1.0);
    EXPECT_NEAR(fan->sector.farMm, 70.0, 2.0);
    EXPECT_NEAR(fan->sector.nearMm, 8.0, 2.0);
    const fusion::PlanePose pose = poseOf(seq);
    for (int x = 2; x < 40; ++x) EXPECT_FALSE(fan->sector.contains(pose, x, 15)) << "label at " << x;
    for (int x = 10; x < 190; x += 7) EXPECT_FALSE(fan->sector.contains(pose, x, 156)) << "trace at " << x;
}
