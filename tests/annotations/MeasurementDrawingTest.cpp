// Measurements are drawn in exports with their values: `phasecast render` of the phantom in a
// 2x2 layout (3D, axial, coronal, the short-axis plane) with a 40.0 mm line lying in the axial
// slice. Against the same export without it: the label "LV 42.7 mm" (its text in the
// measurement colour) appears where the layout puts it in the axial and the 3D view, the line
// passes through its midpoint there, and the coronal view, whose plane the line leaves by more
// than half a slice, is unchanged to the byte.
#include "support/ImageCompare.h"
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "annotations/AnnotationContent.h"
#include "annotations/AnnotationLayout.h"
#include "annotations/MeasurementDrawing.h"
#include "fusion/MeasurementViews.h"
#include "fusion/SceneFrame.h"
#include "io/scene/SceneFile.h"
#include "io/video/PngWriter.h"
#include "render/LayoutRenderer.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

constexpr ivec2 PictureSize{800, 600};

int measurementColoured(const fusion::RgbaImage& image, int x0, int y0, int x1, int y1) {
    const auto& c = annotations::MeasurementColour;
    int n = 0;
    for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
            const std::uint8_t* p = image.at(x, y);
            n += std::max({std::abs(p[0] - c[0]), std::abs(p[1] - c[1]), std::abs(p[2] - c[2])}) <= 40;
        }
    return n;
}

}  // namespace

TEST(MeasurementDrawing, AnExportShowsTheLineAndItsValueInTheViewsItLiesIn) {
    const fs::path root = test::scratchDir("measurement-drawing");
    const test::CommandResult made = test::runPhasecast("phantom --out " + quoted((root / "phantom").string()) + " --size 32 --phases 4");
    ASSERT_EQ(made.exitCode, 0) << made.output;
    fusion::Scene scene = io::readScene(root / "phantom" / "scene.json");
    const dvec3 c = fusion::centredCursor(scene).world;
    scene.workspace.layout = fusion::LayoutKind::TwoByTwo;
    scene.workspace.views.clear();
    for (const char* v : {"3d", "axial", "coronal", "plane:1"}) scene.workspace.views.push_back({*fusion::ViewSpec::parse(v)});
    scene.workspace.cursor = fusion::WorldCursor{c};
    scene.playback.playing = false;
    scene.playback.phase = 0.0;
    io::writeScene(scene, root / "without.json", io::Overwrite::Yes);
    // In the axial plane through the cursor, 10 mm off the coronal plane at one end (slices 5 mm).
    scene.measurements = {{"LV", fusion::MeasurementKind::Distance, false, {{0.0, {c + dvec3(-20, 0, 0), c + dvec3(20, 15, 0)}}}}};
    io::writeScene(scene, root / "with.json", io::Overwrite::Yes);
    const auto render = [&](const char* name) {
        const test::CommandResult r = test::runPhasecast("render " + quoted((root / (std::string(name) + ".json")).string()) + " --out " +
                                                         quoted((root / name).string()) + " --size 800x600 --phases 0 --quiet --overwrite");
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return io::readPng(root / name / "phase_000.png");
    };
    const fusion::RgbaImage with = render("with"), without = render("without");
    ASSERT_EQ(with.width, PictureSize.x);
    // Written only when an expectation fails (the message is built then).
    const auto failure = [&] { return test::writeFailureImages("measurement-drawing", with, without); };

    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
    const std::vector<render::ViewRect> rects = render::layoutViewRects(scene.workspace.layout, PictureSize);
    const annotations::AnnotationFonts fonts;
    int drawnIn = 0;
    for (int v = 0; v < 3; ++v) {
        const render::ViewRect& r = rects[v];
        const int left = r.origin.x, top = PictureSize.y - (r.origin.y + r.size.y);
        std::optional<fusion::SliceGeometry> g;
        if (v > 0) g = fusion::sliceGeometry(scene, frame, scene.workspace.views[v], {c}, r.size);
        const auto overlays = fusion::measurementOverlays(scene, frame, scene.camera, g, r.size);
        if (v == 2) {
            EXPECT_TRUE(overlays.empty()) << "the line leaves the coronal slice";
            for (int y = top; y < top + r.size.y; ++y)
                ASSERT_EQ(std::memcmp(with.at(left, y), without.at(left, y), 4 * std::size_t(r.size.x)), 0) << "coronal row " << y << failure();
            continue;
        }
        ASSERT_EQ(overlays.size(), 1u) << "view " << v;
        EXPECT_EQ(overlays[0].label, "LV 42.7 mm");
        ++drawnIn;
        const float font = annotations::layoutAnnotations(fonts, PictureSize, r, annotations::sceneAnnotations(scene, frame)).fontPixels;
        // The label's text: a few font heights wide, one high, from its corner.
        const ImVec2 corner = annotations::measurementLabelCorner(overlays[0], font);
        const int x0 = left + int(corner.x), y0 = top + int(corner.y), x1 = x0 + int(5 * font), y1 = y0 + int(font);
        EXPECT_GE(measurementColoured(with, x0, y0, x1, y1), int(0.5 * font)) << "view " << v << " label at " << x0 << ", " << y0 << failure();
        EXPECT_EQ(measurementColoured(without, x0, y0, x1, y1), 0) << "view " << v;
        // The line through its midpoint (anti-aliased: a pixel of the 3x3 around it).
        const dvec2 mid = 0.5 * (overlays[0].pixels[0] + overlays[0].pixels[1]);
        const int mx = left + int(mid.x), my = top + int(mid.y);
        EXPECT_GE(measurementColoured(with, mx - 1, my - 1, mx + 2, my + 2), 1) << "view " << v << " midpoint";
        EXPECT_EQ(measurementColoured(without, mx - 1, my - 1, mx + 2, my + 2), 0) << "view " << v;
    }
    EXPECT_EQ(drawnIn, 2);
}
