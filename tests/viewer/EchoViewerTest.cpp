// Issue 20 in the viewer under Xvfb: the real echo added to a real ACDC MR lands on the cursor
// at a heart's size (the assumed cardiac depth) with its grey B-mode fan detected; entering its
// scale keeps the fan on the same pixels and its centre on the cursor; a standard echo view lays
// it out from the MR's axes; and a poor landmark fit, loaded from an MNI .tag file, is shown to
// 0.1 mm and applied only once accepted.
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "fusion/Landmarks.h"
#include "fusion/PlanePlacement.h"
#include "fusion/SceneFrame.h"
#include "fusion/Views.h"
#include "io/scene/MniTagFile.h"
#include "io/scene/SceneFile.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

class EchoViewerTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
        dir = test::scratchDir(std::string("viewer-echo-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    test::CommandResult view(const fs::path& file, const std::string& script) {
        return test::runPhasecast("view " + quoted(file.string()) + " --size 200x150 --script " + quoted(script));
    }
    fs::path dir;
};

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// The plane's picture in the world at phase 0: its centre and its width and height in mm.
struct PlaneInWorld {
    dvec3 centre, fanCentre;
    double width, height;
};

PlaneInWorld planeInWorld(const fusion::Scene& s) {
    const dmat4 worldFromTexture = fusion::frameAt(s, 0.0).planes.at(0).worldFromTexture;
    const fusion::PlaneLayer& p = s.planes.at(0);
    const dmat4 worldFromImage = p.registration.at(0.0) * p.worldFromImage.at(0);
    const fusion::Sector* fan = p.sector == fusion::SectorMode::Fan ? &p.fan : nullptr;
    return {transformPoint(worldFromTexture, dvec3(0.5)),
            transformPoint(worldFromImage, fusion::placementCentre(p.images->geometry, fan)),
            glm::length(dvec3(worldFromTexture[0])), glm::length(dvec3(worldFromTexture[1]))};
}

}  // namespace

TEST_F(EchoViewerTest, TheRealEchoLandsOnTheCursorOfAnAcdcMrAtAHeartsSize) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    const fs::path mr = test::dataDir() / "mr-4d-acdc/patient001/patient001_4d.nii.gz";
    const fs::path echo = test::dataDir() / "us-2d-echo/US-PAL-8-10x-echo.dcm";
    const std::string m = "US-PAL-8-10x-echo";
    const auto r = view(mr, "pause; add " + echo.string() + "; save " + (dir / "added.json").string() + "; scale " + m +
                                " mm-per-px 0.453; save " + (dir / "scaled.json").string() + "; echo-view " + m + " a4c; save " +
                                (dir / "a4c.json").string() + "; quit");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(count(r.output, "assumed image depth of 160 mm"), 1u) << "said once: " << r.output;

    // Added: centred on the cursor (the MR's centre), 600 x 430 pixels at 160 mm / 430 rows.
    const fusion::Scene added = io::readScene(dir / "added.json");
    ASSERT_EQ(added.planes.size(), 1u);
    const dvec3 cursor = added.workspace.cursor.value_or(fusion::centredCursor(added)).world;
    const PlaneInWorld a = planeInWorld(added);
    EXPECT_LT(glm::distance(a.centre, cursor), 20.0) << "the echo's centre is on the cursor";
    EXPECT_LT(glm::distance(a.fanCentre, cursor), 1e-6) << "its fan's centre exactly";
    EXPECT_LE(std::max(a.width, a.height), 250.0);
    EXPECT_NEAR(a.height, 160.0, 1e-6);
    // Its grey B-mode fan (FanDetectionTest has the traced one): 40 degrees either side.
    ASSERT_EQ(added.planes[0].sector, fusion::SectorMode::Fan);
    EXPECT_NEAR(added.planes[0].fan.halfAngleDegrees, 40.0, 2.0);
    // In the acquired slice plane: the plane's normal along the MR's slice axis.
    const dvec3 slice = glm::normalize(added.volumes[0].sequence->geometry.direction[2]);
    const dvec3 normal = glm::normalize(glm::cross(dvec3(fusion::frameAt(added, 0.0).planes[0].worldFromTexture[0]),
                                                   dvec3(fusion::frameAt(added, 0.0).planes[0].worldFromTexture[1])));
    EXPECT_NEAR(std::abs(glm::dot(normal, slice)), 1.0, 1e-9);

    // The scale entered: the fan stays on its pixels (its radii scale with them), the picture
    // grows about the fan's centre, which stays on the cursor.
    const fusion::Scene scaled = io::readScene(dir / "scaled.json");
    const fusion::PlaneLayer &before = added.planes[0], &after = scaled.planes[0];
    EXPECT_NEAR(after.images->geometry.spacing.y, 0.453, 1e-12);
    const double oldMm = before.images->geometry.spacing.y;
    EXPECT_NEAR(after.fan.farMm / 0.453, before.fan.farMm / oldMm, 1e-6);
    EXPECT_NEAR(after.fan.nearMm / 0.453, before.fan.nearMm / oldMm, 1e-6);
    EXPECT_EQ(after.fan.apexPixel, before.fan.apexPixel);
    const PlaneInWorld b = planeInWorld(scaled);
    EXPECT_LT(glm::distance(b.fanCentre, cursor), 1e-6);
    EXPECT_NEAR(b.height, 430 * 0.453, 1e-6);

    // Apical four-chamber: a long-axis plane, the depth along the MR's slice axis.
    const fusion::Scene a4c = io::readScene(dir / "a4c.json");
    const dmat4 t = fusion::frameAt(a4c, 0.0).planes[0].worldFromTexture;
    EXPECT_NEAR(glm::dot(glm::normalize(dvec3(t[0])), slice), 0.0, 1e-9);
    EXPECT_NEAR(std::abs(glm::dot(glm::normalize(dvec3(t[1])), slice)), 1.0, 1e-9);
    EXPECT_LT(glm::distance(planeInWorld(a4c).fanCentre, cursor), 1e-6);
}

TEST_F(EchoViewerTest, APoorLandmarkFitIsShownAndAppliedOnlyOnceAccepted) {
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted((dir / "ph").string()) + " --size 32 --phases 2").exitCode, 0);
    const fs::path scene = dir / "ph" / "scene.json";
    // Five pairs that no rigid motion aligns: the moving points of a 10 mm shift, two of them
    // 30 mm off. Written as an MNI tag file (RAS on disk), the first volume the MR.
    io::MniTagPoints tag;
    const dvec3 mrPoints[5] = {{0, 0, 0}, {20, 0, 0}, {0, 20, 0}, {0, 0, 20}, {15, 15, 15}};
    for (int i = 0; i < 5; ++i) {
        tag.first.push_back(mrPoints[i]);
        tag.second.push_back(mrPoints[i] + dvec3(10, 0, 0) + (i >= 3 ? dvec3(0, 30.0 * (i == 3 ? 1 : -1), 0) : dvec3(0)));
    }
    io::writeMniTagFile(tag, dir / "poor.tag", io::Overwrite::No);
    fusion::LandmarkPairs pairs{tag.first, tag.second};
    const double fre = fusion::fitLandmarks(pairs).freMm;  // the CPU fit the viewer shows
    ASSERT_GT(fre, 5.0);
    const auto r = view(scene, "pause; landmarks 1; landmark-file " + (dir / "poor.tag").string() + "; fit; save " +
                                   (dir / "refused.json").string() + "; fit accept-poor; save " + (dir / "accepted.json").string() +
                                   "; quit");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    char shown[64];
    std::snprintf(shown, sizeof shown, "FRE %.1f mm", fre);
    EXPECT_NE(r.output.find(std::string("landmark fit: ") + shown + ", TRE: no targets: poor (FRE > 5.0 mm or TRE > 10.0 mm): not applied"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("applied as accepted"), std::string::npos) << r.output;
    const fusion::Scene original = io::readScene(scene), refused = io::readScene(dir / "refused.json"),
                        accepted = io::readScene(dir / "accepted.json");
    ASSERT_GE(refused.volumes.size(), 2u);
    const dmat4 was = original.volumes[1].registration.at(0.0), kept = refused.volumes[1].registration.at(0.0),
                applied = accepted.volumes[1].registration.at(0.0);
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(kept[c][k], was[c][k], 1e-9) << "refused: the registration is as it was";
    // Accepted: the fit itself, which moves the points by about the 10 mm shift back.
    EXPECT_LT(glm::distance(transformPoint(applied, mrPoints[0] + dvec3(10, 0, 0)), mrPoints[0]), 15.0);
    EXPECT_GT(glm::distance(dvec3(applied[3]), dvec3(was[3])), 1.0) << "accepted: the registration changed";
    ASSERT_EQ(accepted.landmarks.size(), 5u);
    EXPECT_LT(glm::distance(accepted.landmarks[3].moving, tag.second[3]), 1e-5) << "the tag's points in LPS";
}

// Opened alone, the echo is a plane that plays its beat; a tracked sweep is a plane that waits on
// its first frame (a sweep is a path through space, not a heart cycle).
TEST_F(EchoViewerTest, AnEchoAndATrackedSweepOpenAloneAsPlanes) {
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    PHASECAST_REQUIRE_DATA("us-tracked-plus/SpinePhantomFreehand.igs.mha");
    const auto echo = view(test::dataDir() / "us-2d-echo/US-PAL-8-10x-echo.dcm", "wait 3; stats; quit");
    ASSERT_EQ(echo.exitCode, 0) << echo.output;
    EXPECT_EQ(echo.output.find("open it from a scene file"), std::string::npos) << echo.output;
    EXPECT_NE(echo.output.find("playing=1"), std::string::npos) << echo.output;
    const auto sweep = view(test::dataDir() / "us-tracked-plus/SpinePhantomFreehand.igs.mha", "wait 3; stats; quit");
    ASSERT_EQ(sweep.exitCode, 0) << sweep.output;
    EXPECT_NE(sweep.output.find("playing=0"), std::string::npos) << sweep.output;
    EXPECT_NE(sweep.output.find(" shown=0 "), std::string::npos) << "on its first frame: " << sweep.output;
}
