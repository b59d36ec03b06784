// `phasecast render` with the review workspace: --views writes one picture per view per phase
// in DIR/<view>/phase_NNN.png (plane:N as plane-N), the 3d one the same picture as a plain
// render, the others different sections; --layout composes one picture whose 3D quadrant is
// the 3D view at that size; bad --layout/--views values are usage errors (exit 2).
#include "support/ImageCompare.h"
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "fusion/Layout.h"
#include "io/video/PngWriter.h"

using namespace phasecast;
using test::quoted;

namespace {
fusion::RgbaImage crop(const fusion::RgbaImage& image, const fusion::PixelRect& r) {
    fusion::RgbaImage out(r.size.x, r.size.y);
    const int top = image.height - (r.origin.y + r.size.y);
    for (int y = 0; y < r.size.y; ++y)
        for (int x = 0; x < r.size.x; ++x) std::copy_n(image.at(r.origin.x + x, top + y), 4, out.at(x, y));
    return out;
}
}  // namespace

TEST(RenderViews, OnePicturePerViewPerPhaseAndAComposedLayout) {
    const auto dir = test::scratchDir("render-views");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted((dir / "ph").string()) + " --size 24 --phases 3").exitCode, 0);
    const std::string scene = quoted((dir / "ph" / "scene.json").string());
    const auto views = test::runPhasecast("render " + scene + " --views 3d,plane:0,axial --out " + quoted((dir / "v").string()) +
                                          " --size 64x48 --phases 0,2 --quiet");
    ASSERT_EQ(views.exitCode, 0) << views.output;
    const auto plain = test::runPhasecast("render " + scene + " --out " + quoted((dir / "plain").string()) +
                                          " --size 64x48 --phases 0 --quiet");
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    for (const char* v : {"3d", "plane-0", "axial"})
        for (const char* p : {"phase_000.png", "phase_002.png"})
            EXPECT_TRUE(std::filesystem::exists(dir / "v" / v / p)) << v << "/" << p;
    const fusion::RgbaImage threeD = io::readPng(dir / "v" / "3d" / "phase_000.png");
    const fusion::RgbaImage plane = io::readPng(dir / "v" / "plane-0" / "phase_000.png");
    const fusion::RgbaImage axial = io::readPng(dir / "v" / "axial" / "phase_000.png");
    EXPECT_EQ(test::compareImages(threeD, io::readPng(dir / "plain" / "phase_000.png")).maxDifference, 0);
    EXPECT_GT(test::coveredFraction(plane), 0.2);
    EXPECT_GT(test::coveredFraction(axial), 0.2);
    EXPECT_GT(test::compareImages(plane, axial).meanDifference, 5.0);
    EXPECT_GT(test::compareImages(axial, io::readPng(dir / "v" / "axial" / "phase_002.png")).meanDifference, 0.5)
        << "the axial slice did not beat";

    // 2x2 at 130x98: its 3D quadrant is the 3D view rendered alone at the quadrant's size.
    const auto layout = test::runPhasecast("render " + scene + " --layout 2x2 --out " + quoted((dir / "l").string()) +
                                           " --size 130x98 --phases 0 --quiet");
    ASSERT_EQ(layout.exitCode, 0) << layout.output;
    const fusion::PixelRect q = fusion::layoutRects(fusion::LayoutKind::TwoByTwo, {130, 98})[0];
    const auto alone = test::runPhasecast("render " + scene + " --out " + quoted((dir / "q").string()) + " --size " +
                                          std::to_string(q.size.x) + "x" + std::to_string(q.size.y) + " --phases 0 --quiet");
    ASSERT_EQ(alone.exitCode, 0) << alone.output;
    const fusion::RgbaImage composed = io::readPng(dir / "l" / "phase_000.png");
    // Only the cursor marker (drawn in layouts with slice views) differs.
    const auto d = test::compareImages(crop(composed, q), io::readPng(dir / "q" / "phase_000.png"));
    EXPECT_LT(d.meanDifference, 2.0);
    EXPECT_GT(d.maxDifference, 50) << "no cursor marker in the 3D quadrant";
}

TEST(RenderViews, BadLayoutsAndViewsAreUsageErrors) {
    const auto dir = test::scratchDir("render-views-bad");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted((dir / "ph").string()) + " --size 16 --phases 2").exitCode, 0);
    const std::string base = "render " + quoted((dir / "ph" / "scene.json").string()) + " --out " + quoted((dir / "o").string()) +
                             " --size 16x16 --quiet ";
    for (const char* args : {"--layout 3x3", "--views 3d,top", "--views plane:9", "--layout 2x2 --views 3d", "--views ''"}) {
        const auto r = test::runPhasecast(base + args);
        EXPECT_EQ(r.exitCode, 2) << args << ": " << r.output;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "o" / "phase_000.png"));
}
