// Interactive adjustment through the viewer under Xvfb (issue 11): a scripted drag in the axial
// view moves the phantom's 3D ultrasound by the world offset between the pixels (all phases) or
// turns it about the cursor around the view's normal (one phase's key); a cine of pictures with
// no scale and no timing gets its pixel size from the image depth and its R peaks marked, and the
// saved session holds both and plays the chosen beat; a fan handle dragged in the plane view
// edits the saved fan.
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "fusion/FanHandles.h"
#include "fusion/Layout.h"
#include "fusion/PoseDrag.h"
#include "fusion/SceneFrame.h"
#include "fusion/Views.h"
#include "io/UserCalibration.h"
#include "io/scene/SceneFile.h"
#include "io/scene/ScenePlaneCalibration.h"
#include "io/video/PngWriter.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

constexpr const char* Window = "200x150";
const ivec2 WindowSize{200, 150};

class AdjustViewerTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
        dir = test::scratchDir(std::string("viewer-adjust-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        scene = dir / "phantom" / "scene.json";
        const test::CommandResult r = test::runPhasecast("phantom --out " + quoted((dir / "phantom").string()) + " --size 32 --phases 4");
        ASSERT_EQ(r.exitCode, 0) << r.output;
    }
    test::CommandResult view(const std::string& script) {
        return test::runPhasecast("view " + quoted(scene.string()) + " --size " + Window + " --script " + quoted(script));
    }
    fs::path dir, scene;
};

std::string format(const char* pattern, double a, double b, double c, double d) {
    char text[160];
    std::snprintf(text, sizeof text, pattern, a, b, c, d);
    return text;
}

void expectMatrixNear(const dmat4& a, const dmat4& b, double tolerance, const std::string& what) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tolerance) << what << ": column " << c << " row " << r;
}

// The axial view filling layout "1" of the window, through `cursor`, as the viewer places it.
fusion::SliceGeometry axialGeometry(const fusion::Scene& s, const dvec3& cursor) {
    fusion::ViewState axial;
    axial.spec.kind = fusion::ViewKind::Axial;
    const fusion::PixelRect rect = fusion::layoutRects(fusion::LayoutKind::Single, WindowSize).at(0);
    return fusion::sliceGeometry(s, fusion::frameAt(s, 0.0), axial, fusion::WorldCursor{cursor}, rect.size);
}

}  // namespace

TEST_F(AdjustViewerTest, ADragInTheAxialViewMovesTheModalityInThatPlane) {
    const fusion::Scene before = io::readScene(scene);
    ASSERT_GE(before.volumes.size(), 2u) << "the phantom has a 3D ultrasound (modality 1)";
    const dvec3 cursor = fusion::centredCursor(before).world + dvec3(3.0, -2.0, 1.0);
    const fusion::SliceGeometry g = axialGeometry(before, cursor);
    const dvec2 from(60.0, 70.0), to(95.0, 52.0);
    const fs::path saved = dir / "moved.json";
    const auto r = view("pause; frame 0; layout 1; views axial; " + format("cursor %.17g %.17g %.17g", cursor.x, cursor.y, cursor.z, 0) +
                        "; wait 1; " + format("drag 1 %g %g %g %g move all", from.x, from.y, to.x, to.y) + "; save " + saved.string() + "; quit");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fusion::Scene after = io::readScene(saved);
    const dvec3 offset = g.worldAt(to) - g.worldAt(from);
    EXPECT_NEAR(offset.z, 0.0, 1e-9);  // in the axial plane
    EXPECT_GT(glm::length(offset), 10.0);
    const fusion::Registration& reg = after.volumes[1].registration;
    ASSERT_FALSE(reg.isIdentity());
    // Every phase moved by the offset.
    for (double phi : {0.0, 0.3, 0.7})
        expectMatrixNear(reg.at(phi), glm::translate(dmat4(1.0), offset) * before.volumes[1].registration.at(phi), 1e-6, "all phases");
    EXPECT_TRUE(after.volumes[0].registration.isIdentity());  // the reference stays
}

TEST_F(AdjustViewerTest, ARotatingDragTurnsOnePhaseAboutTheCursorAroundTheViewNormal) {
    const fusion::Scene before = io::readScene(scene);
    const dvec3 cursor = fusion::centredCursor(before).world;
    const fusion::SliceGeometry g = axialGeometry(before, cursor);
    const dvec2 pivot = g.pixelAt(cursor);
    const dvec2 from = pivot + dvec2(30.0, 0.0), to = pivot + dvec2(0.0, -30.0);  // a quarter turn, counter-clockwise
    const fs::path saved = dir / "turned.json";
    const auto r = view("pause; frame 0; layout 1; views axial; " + format("cursor %.17g %.17g %.17g", cursor.x, cursor.y, cursor.z, 0) +
                        "; wait 1; " + format("drag 1 %g %g %g %g rotate phase", from.x, from.y, to.x, to.y) + "; save " + saved.string() + "; quit");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fusion::Scene after = io::readScene(saved);
    const fusion::Registration& reg = after.volumes[1].registration;
    const auto& phases = after.referenceSequence()->framePhases;
    ASSERT_EQ(reg.referenceFromModality.size(), phases.size());  // one key per reference frame
    const dmat4 turn = fusion::rotationAbout(cursor, g.normal(), glm::radians(90.0));
    for (std::size_t k = 0; k < reg.phases.size(); ++k) {
        const dmat4 was = before.volumes[1].registration.at(reg.phases[k]);
        // frame 0 is shown: only its key turned.
        expectMatrixNear(reg.referenceFromModality[k], reg.phases[k] == phases[0] ? turn * was : was, 1e-6,
                         "key " + std::to_string(k));
    }
    // A drag of the reference, or outside any slice view, is refused (exit 2).
    EXPECT_EQ(view("pause; layout 1; views axial; drag 0 10 10 20 20; quit").exitCode, 2);
    EXPECT_EQ(view("pause; layout 1; views 3d; drag 1 10 10 20 20; quit").exitCode, 2);
}

TEST_F(AdjustViewerTest, ACineWithoutScaleOrTimingGetsBothFromTheUserAndKeepsThem) {
    // 12 pictures 40 x 30: no pixel size, no frame times (a folder of PNGs).
    const fs::path cine = dir / "echo";
    fs::create_directories(cine);
    for (int k = 0; k < 12; ++k) {
        fusion::RgbaImage frame(40, 30);
        for (int y = 0; y < 30; ++y)
            for (int x = 0; x < 40; ++x) {
                std::uint8_t* p = frame.at(x, y);
                p[0] = p[1] = p[2] = std::uint8_t(20 + (x * 7 + y * 3 + k * 11) % 200);
                p[3] = 255;
            }
        char name[32];
        std::snprintf(name, sizeof name, "frame%02d.png", k);
        io::writePng(frame, cine / name, io::Overwrite::No);
    }
    const fs::path saved = dir / "calibrated.json";
    // Phase 5/12 shows frame 5 of the evenly spaced cine: "rpeak echo" marks it; then 1 and 9.
    const auto r = view("pause; add " + cine.string() + "; scale echo depth 60; phase 0.4167; rpeak echo; rpeak echo 1; rpeak echo 9; beat echo 1; save " +
                        saved.string() + "; quit");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("warning: echo has no pixel size"), std::string::npos) << r.output;  // said at once, named
    EXPECT_NE(r.output.find("pixel size entered by the user: 2.0000 mm per pixel (image depth 60.0 mm)"), std::string::npos) << r.output;

    const fusion::Scene s = io::readScene(saved);
    const fusion::PlaneLayer& echo = s.planes.back();
    ASSERT_EQ(echo.name, "echo");
    EXPECT_EQ(echo.calibration.mmPerPixel, 2.0);  // 60 mm over 30 rows
    EXPECT_EQ(echo.calibration.rPeakFrames, (std::vector<int>{1, 5, 9}));
    EXPECT_EQ(echo.calibration.beat, 1);
    EXPECT_EQ(echo.images->geometry.spacing.x, 2.0);
    ASSERT_EQ(echo.sourceImages->frameCount(), 12u);  // every frame kept
    ASSERT_EQ(echo.images->frameCount(), 4u);         // beat 1 plays: frames 5-8
    for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(*echo.images->frames[k], *echo.sourceImages->frames[5 + k]);
    // R on the MR's end-diastole, a quarter cycle a frame.
    const double ed = io::rPeakTargetPhase(s);
    for (std::size_t k = 0; k < 4; ++k) {
        double want = ed + 0.25 * double(k);
        want -= std::floor(want);
        EXPECT_NEAR(echo.images->framePhases[k], want, 1e-9) << k;
    }
    // A beat that is not there, or an R frame past the end, is refused (exit 3) naming the plane.
    const auto bad = view("pause; add " + cine.string() + "; rpeak echo 12; quit");
    EXPECT_EQ(bad.exitCode, 3) << bad.output;
    EXPECT_NE(bad.output.find("echo"), std::string::npos) << bad.output;
    EXPECT_EQ(view("pause; add " + cine.string() + "; scale echo depth 0; quit").exitCode, 2);  // never a 0 mm pixel
}

TEST_F(AdjustViewerTest, AFanHandleDraggedInThePlaneViewEditsTheSavedFan) {
    const fusion::Scene before = io::readScene(scene);
    ASSERT_FALSE(before.planes.empty());
    const std::size_t m = before.volumes.size();  // the first plane
    // The plane view of plane 0 fills layout 1; the far handle goes to the view's centre.
    const fs::path saved = dir / "fan.json";
    const auto r = view("pause; frame 0; layout 1; views plane:0; wait 1; fan " + std::to_string(m) + " far 100 75; save " +
                        saved.string() + "; quit");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fusion::Scene after = io::readScene(saved);
    const fusion::PlaneLayer& p = after.planes[0];
    ASSERT_EQ(p.sector, fusion::SectorMode::Fan);
    // Where the view's centre is on the image: the far radius is its distance from the apex.
    fusion::ViewState planeView;
    planeView.spec = {fusion::ViewKind::Plane, 0};
    const fusion::SceneFrame frame = fusion::frameAt(before, 0.0);
    const fusion::PixelRect rect = fusion::layoutRects(fusion::LayoutKind::Single, WindowSize).at(0);
    const fusion::SliceGeometry g =
        fusion::sliceGeometry(before, frame, planeView, fusion::centredCursor(before), rect.size);
    const dvec3 tex = transformPoint(glm::inverse(frame.planes.at(0).worldFromTexture), g.worldAt({100.0, 75.0}));
    const fusion::VolumeGeometry& image = before.planes[0].images->geometry;
    const dvec2 pixel(tex.x * image.dims.x - 0.5, tex.y * image.dims.y - 0.5);
    const fusion::Sector start = before.planes[0].sector == fusion::SectorMode::Fan ? before.planes[0].fan : fusion::Sector{};
    const dvec2 apex = fusion::fanApex(start, {image.dims.x, image.dims.y});
    EXPECT_NEAR(p.fan.farMm, glm::length((pixel - apex) * dvec2(image.spacing)), 1e-6);
    EXPECT_EQ(p.fan.halfAngleDegrees, start.halfAngleDegrees);  // only the far radius changed
}

TEST_F(AdjustViewerTest, TheRealEchoGetsADepthAndAnRPeakInTheViewer) {
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    // The echo has a Frame Time but no pixel size and no R waves (tests/io/DicomRealDataTest.cpp).
    const fs::path echo = test::dataDir() / "us-2d-echo/US-PAL-8-10x-echo.dcm";
    const fs::path saved = dir / "echo.json";
    const auto r = view("pause; add " + echo.string() + "; scale US-PAL-8-10x-echo depth 129; rpeak US-PAL-8-10x-echo 3; save " +
                        saved.string() + "; quit");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("warning: US-PAL-8-10x-echo has no pixel size"), std::string::npos) << r.output;
    const auto said = [](const std::string& output) {
        std::size_t n = 0;
        for (std::size_t at = output.find("assumed image depth"); at != std::string::npos; at = output.find("assumed image depth", at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(said(r.output), 1u) << "said once, when the echo is added: " << r.output;
    // The session gives the echo its scale: opening it says nothing about an assumed depth.
    const auto reopened = test::runPhasecast("view " + quoted(saved.string()) + " --size " + Window + " --script quit");
    ASSERT_EQ(reopened.exitCode, 0) << reopened.output;
    EXPECT_EQ(said(reopened.output), 0u) << reopened.output;
    const fusion::Scene s = io::readScene(saved);
    const fusion::PlaneLayer& p = s.planes.back();
    EXPECT_NEAR(p.images->geometry.spacing.y, 129.0 / 430.0, 1e-12);  // 430 rows
    ASSERT_EQ(p.images->frameCount(), 10u);  // one R peak: the cine is one cycle, every frame plays
    const double ed = io::rPeakTargetPhase(s);
    for (std::size_t k = 0; k < 10; ++k) {
        double want = ed + double((int(k) - 3 + 10) % 10) / 10.0;
        want -= std::floor(want);
        EXPECT_NEAR(p.images->framePhases[k], want, 1e-9) << k;
    }
}
