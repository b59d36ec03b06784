// The review workspace through the viewer under Xvfb: every layout's capture equals
// `phasecast render --layout` of the same phase and shows what it should (each view is not
// blank, the slice views differ from one another); a click in the axial view moves the world
// cursor to the computed point (saved in the session), moves the crosshair of the coronal and
// sagittal views and, in the 3D view, only the cursor's marker; the wheel steps one voxel; a
// click in the 3D view puts the cursor on the volume's first opaque point under it.
#include "support/ImageCompare.h"
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "fusion/Layout.h"
#include "fusion/RayPick.h"
#include "fusion/SceneFrame.h"
#include "fusion/SliceDrawing.h"
#include "fusion/Views.h"
#include "io/video/PngWriter.h"
#include "io/scene/SceneFile.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace phasecast;
using namespace phasecast::test;
namespace fs = std::filesystem;

namespace {

constexpr const char* Window = "200x150";
const ivec2 WindowSize{200, 150};

// The pixels of one view rectangle (GL convention, lower-left origin) of a picture.
fusion::RgbaImage crop(const fusion::RgbaImage& image, const fusion::PixelRect& r) {
    fusion::RgbaImage out(r.size.x, r.size.y);
    const int top = image.height - (r.origin.y + r.size.y);
    for (int y = 0; y < r.size.y; ++y)
        for (int x = 0; x < r.size.x; ++x) std::copy_n(image.at(r.origin.x + x, top + y), 4, out.at(x, y));
    return out;
}

class ViewerLayoutTest : public ::testing::Test {
protected:
    static inline fs::path root;
    static inline fs::path scene;

    static void SetUpTestSuite() {
        root = fs::temp_directory_path() / ("phasecast-viewer-layouts-" + std::to_string(::getpid()));
        fs::remove_all(root);
        fs::create_directories(root);
        scene = root / "phantom" / "scene.json";
        const CommandResult r = runPhasecast("phantom --out " + quoted((root / "phantom").string()) + " --size 32 --phases 4");
        ASSERT_EQ(r.exitCode, 0) << r.output;
    }
    static void TearDownTestSuite() { fs::remove_all(root); }

    void SetUp() override {
        if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
        dir = root / ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::create_directories(dir);
    }

    CommandResult view(const std::string& layout, const std::string& script, const fs::path& capture) {
        return runPhasecast("view " + quoted(scene.string()) + " --size " + Window + " --layout " + layout + " --script " +
                            quoted(script) + (capture.empty() ? std::string() : " --capture " + quoted(capture.string())));
    }
    fs::path render(const std::string& layout) {
        const fs::path out = dir / ("render-" + layout);
        const CommandResult r = runPhasecast("render " + quoted(scene.string()) + " --out " + quoted(out.string()) +
                                             " --layout " + layout + " --size " + Window + " --phases 0 --quiet --overwrite");
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return out / "phase_000.png";
    }
    fs::path dir;
};

}  // namespace

TEST_F(ViewerLayoutTest, EveryLayoutCapturesWhatRenderWritesAndShowsEachView) {
    for (const char* name : {"1", "1x2", "2x2", "1+3", "plane", "cardiac"}) {
        const fusion::LayoutKind layout = *fusion::parseLayout(name);
        const fs::path capture = dir / (std::string("capture-") + name + ".png");
        const CommandResult r = view(name, "pause; frame 0", capture);
        ASSERT_EQ(r.exitCode, 0) << name << ": " << r.output;
        const fusion::RgbaImage captured = io::readPng(capture), rendered = io::readPng(render(name));
        const ImageDifference d = compareImages(captured, rendered);
        EXPECT_LE(d.maxDifference, 1) << name << ": " << writeFailureImages(std::string("layout-") + name, captured, rendered);

        const std::vector<fusion::PixelRect> rects = fusion::layoutRects(layout, WindowSize);
        std::vector<fusion::RgbaImage> views;
        for (const fusion::PixelRect& rect : rects) {
            views.push_back(crop(captured, rect));
            EXPECT_GT(coveredFraction(views.back()), 0.05) << name << ": view " << views.size() - 1 << " is blank";
        }
        // Every two views of a layout show different things (3D, slices, plane).
        for (std::size_t i = 0; i < views.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (views[i].width == views[j].width && views[i].height == views[j].height)
                    EXPECT_GT(compareImages(views[i], views[j]).meanDifference, 2.0) << name << ": views " << i << " and " << j;
    }
}

TEST_F(ViewerLayoutTest, AClickInAxialMovesTheCursorAndTheOtherSlicesFollow) {
    const fs::path session = dir / "clicked.json";
    // Slot 1 of 2x2 is axial (top right); click a quarter of the way into it.
    const std::vector<fusion::PixelRect> rects = fusion::layoutRects(fusion::LayoutKind::TwoByTwo, WindowSize);
    const fusion::PixelRect axialRect = rects[1];
    const int top = WindowSize.y - (axialRect.origin.y + axialRect.size.y);
    const dvec2 local(0.25 * axialRect.size.x, 0.7 * axialRect.size.y);
    const dvec2 window(axialRect.origin.x + local.x, top + local.y);
    char click[64];
    std::snprintf(click, sizeof click, "click %g %g", window.x, window.y);
    ASSERT_EQ(view("2x2", "pause; frame 0", dir / "before.png").exitCode, 0);
    const CommandResult r = view("2x2", std::string("pause; frame 0; wait 1; ") + click + "; save " + session.string(), dir / "after.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;

    // Where the click must have put the cursor, from the view model on the same scene.
    const fusion::Scene s = io::readScene(scene);
    const fusion::SceneFrame frame = fusion::frameAt(s, 0.0);
    fusion::ViewState axial;
    axial.spec.kind = fusion::ViewKind::Axial;
    const fusion::SliceGeometry g = fusion::sliceGeometry(s, frame, axial, fusion::centredCursor(s), axialRect.size);
    const dvec3 expected = g.worldAt(local);
    std::ifstream in(session);
    const nlohmann::json saved = nlohmann::json::parse(in);
    ASSERT_TRUE(saved["workspace"].contains("cursor")) << saved.dump();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(saved["workspace"]["cursor"][c].get<double>(), expected[c], 1e-6) << c;

    const fusion::RgbaImage before = io::readPng(dir / "before.png"), after = io::readPng(dir / "after.png");
    // In the 3D view only the cursor's marker moved: every changed pixel lies on the marker at
    // the old or the new cursor (segments projected by the view model), and some did change.
    {
        const auto [lo, hi] = fusion::sliceFitBounds(s, frame);
        const double half = 0.04 * glm::length(hi - lo);
        std::vector<fusion::ColouredSegment> marks = fusion::cursorMarker(s.camera, rects[0].size, fusion::centredCursor(s), half);
        for (const auto& m : fusion::cursorMarker(s.camera, rects[0].size, fusion::WorldCursor{expected}, half)) marks.push_back(m);
        ASSERT_EQ(marks.size(), 6u);
        const fusion::RgbaImage a = crop(before, rects[0]), b = crop(after, rects[0]);
        int changed = 0;
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x) {
                if (std::equal(a.at(x, y), a.at(x, y) + 3, b.at(x, y))) continue;
                ++changed;
                double nearest = 1e9;
                for (const auto& m : marks) nearest = std::min(nearest, fusion::distanceToSegment({x + 0.5, y + 0.5}, m.segment));
                EXPECT_LE(nearest, 1.0) << "3D view pixel (" << x << ", " << y << ") changed off the cursor marker";
            }
        EXPECT_GT(changed, 4) << "the 3D cursor marker did not move";
    }
    for (std::size_t slot : {2u, 3u})
        EXPECT_GT(compareImages(crop(before, rects[slot]), crop(after, rects[slot])).meanDifference, 0.5)
            << "slice view " << slot << " did not follow the cursor";
    // The coronal crosshair's vertical line is at the cursor's x.
    fusion::ViewState coronal;
    coronal.spec.kind = fusion::ViewKind::Coronal;
    const fusion::SliceGeometry cg = fusion::sliceGeometry(s, frame, coronal, fusion::WorldCursor{expected}, rects[2].size);
    const fusion::RgbaImage coronalAfter = crop(after, rects[2]);
    const int column = int(std::floor(cg.pixelAt(expected).x));
    const std::uint8_t* px = coronalAfter.at(column, 2);
    EXPECT_TRUE(px[1] > 200 && px[0] < 150) << "no green crosshair at column " << column << " of coronal";
}

TEST_F(ViewerLayoutTest, TheWheelInAxialStepsOneVoxel) {
    const fs::path session = dir / "scrolled.json";
    const std::vector<fusion::PixelRect> rects = fusion::layoutRects(fusion::LayoutKind::TwoByTwo, WindowSize);
    const fusion::PixelRect r = rects[1];
    char scroll[64];
    std::snprintf(scroll, sizeof scroll, "scroll %d %d 2", r.origin.x + r.size.x / 2, WindowSize.y - r.origin.y - r.size.y / 2);
    const CommandResult result = view("2x2", std::string("pause; wait 1; ") + scroll + "; save " + session.string() + "; quit", {});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    const fusion::Scene s = io::readScene(scene);
    const dvec3 start = fusion::centredCursor(s).world;
    std::ifstream in(session);
    const nlohmann::json saved = nlohmann::json::parse(in);
    // The phantom's grid is axis-aligned at 160 mm / 32 voxels: two notches are 10 mm towards
    // the feet (the axial view is seen from below), x and y unchanged.
    const double spacing = s.volumes[0].sequence->geometry.spacing.z;
    EXPECT_NEAR(saved["workspace"]["cursor"][2].get<double>(), start.z - 2 * spacing, 1e-6);
    EXPECT_NEAR(saved["workspace"]["cursor"][0].get<double>(), start.x, 1e-6);
    EXPECT_NEAR(saved["workspace"]["cursor"][1].get<double>(), start.y, 1e-6);
}

TEST_F(ViewerLayoutTest, AClickInThe3DViewPutsTheCursorOnTheVolume) {
    const fs::path session = dir / "picked.json";
    const fusion::PixelRect r = fusion::layoutRects(fusion::LayoutKind::TwoByTwo, WindowSize)[0];
    const dvec2 local(0.5 * r.size.x, 0.5 * r.size.y);  // the heart is in the middle
    char click[64];
    std::snprintf(click, sizeof click, "click %g %g", r.origin.x + local.x, WindowSize.y - r.origin.y - r.size.y + local.y);
    const CommandResult result = view("2x2", std::string("pause; frame 0; wait 1; ") + click + "; save " + session.string() + "; quit", {});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    // The first opaque point of the MR along the ray through that pixel of the 3D view.
    const fusion::Scene s = io::readScene(scene);
    const auto hit = fusion::pickVolume(s, fusion::frameAt(s, 0.0), 0, fusion::rayThroughPixel(s.camera, r.size, local));
    ASSERT_TRUE(hit);
    std::ifstream in(session);
    const nlohmann::json saved = nlohmann::json::parse(in);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(saved["workspace"]["cursor"][c].get<double>(), hit->world[c], 1e-6) << c;
}

// A thick-slice cine stack (ACDC's 10 mm short-axis slices) opened alone opens in the cardiac
// workspace, the 3D view beside the acquired short axis: the viewer's capture without --layout is
// `render --layout cardiac` of the same phase, and not the single 3D view `render` writes alone.
TEST_F(ViewerLayoutTest, AThickSliceStackOpensInTheCardiacWorkspace) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    const fs::path nii = dataDir() / "mr-4d-acdc" / "patient001" / "patient001_4d.nii.gz";
    const fs::path capture = dir / "opened.png";
    const CommandResult v = runPhasecast("view " + quoted(nii.string()) + " --size " + Window + " --script " +
                                         quoted("pause; frame 0; stats") + " --capture " + quoted(capture.string()));
    ASSERT_EQ(v.exitCode, 0) << v.output;
    const auto rendered = [&](const std::string& extra) {
        const fs::path out = dir / ("render" + extra.substr(extra.find_last_of(' ') + 1));
        const CommandResult r = runPhasecast("render " + quoted(nii.string()) + " --out " + quoted(out.string()) + " --size " +
                                             Window + " --phases 0 --quiet --overwrite" + extra);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return io::readPng(out / "phase_000.png");
    };
    const fusion::RgbaImage captured = io::readPng(capture), cardiac = rendered(" --layout cardiac"), alone = rendered(" --layout 1");
    const ImageDifference d = compareImages(captured, cardiac);
    EXPECT_LE(d.maxDifference, 1) << writeFailureImages("layout-acdc-cardiac", captured, cardiac);
    EXPECT_GT(compareImages(captured, alone).meanDifference, 2.0) << "not the single 3D view";
}
