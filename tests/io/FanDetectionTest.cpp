// Fan detection (fusion/FanDetection): on the real echo, the detected sector is the grey B-mode
// fan traced by hand (tests/io/fixtures/echo-bmode-fan.json), with the colour-Doppler box inside
// it, and leaves out what is burnt into the picture — the text, the colour scale and the ECG
// trace, at places read off the picture by eye (boxes below); on a simulated cine with a known
// fan, static text and a moving thin trace, the fitted apex, angle and depth are the truth.
#include "fusion/FanDetection.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>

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
    // What the scanner burnt in, in the 600 x 430 frame. (The speckled triangle at the top centre
    // is no thumbnail: it is the fan's near field, its sides on the fan's edges and its tip the apex.)
    const Box overlays[] = {
        {"text XMIT..PROC", 0, 0, 185, 75},
        {"text ID..14HZ", 0, 110, 80, 245},
        {"colour scale", 540, 0, 599, 170},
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
    // the bright pericardium at the bottom, points near both sides of the fan, the near field.
    for (const dvec2 p : {dvec2(263, 104), dvec2(347, 104), dvec2(228, 295), dvec2(412, 282), dvec2(300, 318),
                          dvec2(150, 290), dvec2(470, 275), dvec2(120, 250), dvec2(300, 40)})
        EXPECT_TRUE(fan->sector.contains(pose, p.x, p.y)) << p.x << ", " << p.y;
    // The geometry: apex at the top centre, 40 degrees each side (the scanner's ruler along the
    // right edge), 16 cm deep (the label "16CM"; 353 pixels to the far corners' markers).
    EXPECT_NEAR(fan->sector.apexPixel.x, 300.0, 6.0);
    EXPECT_NEAR(fan->sector.apexPixel.y, 3.5, 8.0);
    EXPECT_NEAR(fan->sector.halfAngleDegrees, 40.0, 2.0);
    EXPECT_NEAR(fan->tiltDegrees, 0.0, 2.0);
    EXPECT_NEAR(fan->sector.farMm, 353.0, 8.0);  // in pixels: the echo has no spacing (1 mm/px)
}

namespace {

// Whether pixel centre (x, y) lies inside the polygon (even-odd rule).
bool insidePolygon(const std::vector<dvec2>& polygon, double x, double y) {
    bool in = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const dvec2 a = polygon[i], b = polygon[j];
        if ((a.y > y) != (b.y > y) && x < a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y)) in = !in;
    }
    return in;
}

}  // namespace

// The issue-20 target: the detected sector covers at least 90 % of the B-mode fan traced by
// hand, and at most 10 % of the detected sector lies outside it. The detector once returned the
// colour-Doppler box (about 15 degrees either side), a third of the fan.
TEST(FanDetection, RealEchoSectorIsTheTracedGreyFanWithTheColourBoxInside) {
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    std::ifstream in(PHASECAST_IO_FIXTURES "/echo-bmode-fan.json");
    ASSERT_TRUE(in) << PHASECAST_IO_FIXTURES "/echo-bmode-fan.json";
    const nlohmann::json traced = nlohmann::json::parse(in);
    std::vector<dvec2> polygon;
    for (const auto& p : traced.at("polygon")) polygon.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
    ASSERT_GE(polygon.size(), 10u);
    const fusion::VolumeSequence seq = io::readVolumeSequence(test::dataDir() / "us-2d-echo/US-PAL-8-10x-echo.dcm");
    const auto fan = fusion::detectFan(seq);
    ASSERT_TRUE(fan);
    const fusion::PlanePose pose = poseOf(seq);
    std::size_t tracedCount = 0, detectedCount = 0, both = 0;
    for (int y = 0; y < 430; ++y)
        for (int x = 0; x < 600; ++x) {
            const bool t = insidePolygon(polygon, x, y), d = fan->sector.contains(pose, x, y);
            tracedCount += t, detectedCount += d, both += t && d;
        }
    ASSERT_GT(tracedCount, 50000u);  // the fan is about 87000 pixels
    const double covered = double(both) / double(tracedCount), outside = double(detectedCount - both) / double(detectedCount);
    EXPECT_GE(covered, 0.90) << "of the traced fan covered";
    EXPECT_LE(outside, 0.10) << "of the detected sector outside the traced fan";
    // The colour box's corners (its blue outline) lie inside.
    for (const dvec2 p : {dvec2(263, 104), dvec2(347, 104), dvec2(226, 296), dvec2(414, 284)})
        EXPECT_TRUE(fan->sector.contains(pose, p.x, p.y)) << p.x << ", " << p.y;
    std::printf("traced fan covered %.1f %%, detected outside it %.1f %% (apex %.1f, %.1f px, %.1f deg each side, %.1f to %.1f px)\n",
                100.0 * covered, 100.0 * outside, fan->sector.apexPixel.x, fan->sector.apexPixel.y, fan->sector.halfAngleDegrees,
                fan->sector.nearMm, fan->sector.farMm);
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
