// Measuring in the viewer under Xvfb, by script: the phantom MR in a 1x2 layout (axial, 3D), an
// LV line placed per phase at two frames by pixels of the axial view computed here from its
// slice geometry, an angle for all phases; the session keeps them (the exact points under the
// pixels, each set at its frame's phase), the markups file holds the same, the status line says
// the value, and the capture at the second frame shows that frame's label; a pixel outside
// every view is refused with exit 2.
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "annotations/MeasurementDrawing.h"
#include "fusion/Layout.h"
#include "fusion/SceneFrame.h"
#include "fusion/Views.h"
#include "io/scene/MeasurementMarkups.h"
#include "io/scene/SceneFile.h"
#include "io/video/PngWriter.h"
#include "render/LayoutRenderer.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

constexpr ivec2 Window{640, 360};

std::string number(double v) {
    char text[48];
    std::snprintf(text, sizeof text, "%.9f", v);
    return text;
}

}  // namespace

TEST(MeasurementViewer, LinesPerPhaseAndAnAngleByScriptKeptInTheSessionAndMarkups) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
    const fs::path dir = test::scratchDir("measurement-viewer");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted((dir / "ph").string()) + " --size 32 --phases 4").exitCode, 0);
    const fs::path mr = dir / "ph" / "mr.nii.gz";
    const auto view = [&](const std::string& script) {
        return test::runPhasecast("view " + quoted(mr.string()) + " --size 640x360 --script " + quoted(script));
    };
    const std::string setUp = "pause; frame 0; layout 1x2; views axial,3d; ";
    const auto before = view(setUp + "save " + (dir / "before.json").string() + "; quit");
    ASSERT_EQ(before.exitCode, 0) << before.output;
    const fusion::Scene scene = io::readScene(dir / "before.json");
    const fusion::WorldCursor at = scene.workspace.cursor.value_or(fusion::centredCursor(scene));
    const dvec3 cursor = at.world;
    const render::ViewRect axialRect = render::layoutViewRects(fusion::LayoutKind::OneByTwo, Window).at(0);
    const fusion::SliceGeometry g =
        fusion::sliceGeometry(scene, fusion::frameAt(scene, 0.0), {*fusion::ViewSpec::parse("axial")}, at, axialRect.size);
    const auto pixelOf = [&](const dvec3& world) {
        const dvec2 p = g.pixelAt(world);
        return number(axialRect.origin.x + p.x) + " " + number(Window.y - (axialRect.origin.y + axialRect.size.y) + p.y);
    };
    const dvec3 a0 = cursor + dvec3(-21.3, 2.1, 0), b0 = cursor + dvec3(19.7, 2.1, 0);  // ED: 41.0 mm
    const dvec3 a1 = cursor + dvec3(-14.2, 2.1, 0), b1 = cursor + dvec3(13.3, -3.4, 0);
    const dvec3 angle[3] = {cursor + dvec3(15, 0, 0), cursor, cursor + dvec3(0, 15, 0)};
    const fs::path session = dir / "session.json", markups = dir / "m.mrk.json", capture = dir / "capture.png";
    const auto placed = view(setUp + "measure LV line " + pixelOf(a0) + " " + pixelOf(b0) + " phase; frame 1; measure LV line " +
                             pixelOf(a1) + " " + pixelOf(b1) + " phase; measure RV-LV angle " + pixelOf(angle[0]) + " " +
                             pixelOf(angle[1]) + " " + pixelOf(angle[2]) + "; save " + session.string() + "; markups " +
                             markups.string() + "; capture " + capture.string() + "; quit");
    ASSERT_EQ(placed.exitCode, 0) << placed.output;
    EXPECT_NE(placed.output.find("LV 41.0 mm"), std::string::npos) << placed.output;
    EXPECT_NE(placed.output.find("RV-LV 90.0\xC2\xB0"), std::string::npos) << placed.output;

    const fusion::Scene saved = io::readScene(session);
    ASSERT_EQ(saved.measurements.size(), 2u);
    const fusion::Measurement& lv = saved.measurements[0];
    EXPECT_EQ(lv.name, "LV");
    ASSERT_TRUE(lv.perPhase);
    ASSERT_EQ(lv.sets.size(), 2u);
    const auto& phases = saved.volumes[0].sequence->framePhases;
    EXPECT_EQ(lv.sets[0].phase, phases[0]);
    EXPECT_EQ(lv.sets[1].phase, phases[1]);
    const dvec3 truth[2][2] = {{a0, b0}, {a1, b1}};
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 2; ++i) EXPECT_LT(glm::length(lv.sets[k].points[i] - truth[k][i]), 1e-5) << "set " << k << " point " << i;
    const fusion::Measurement& rvlv = saved.measurements[1];
    EXPECT_FALSE(rvlv.perPhase);
    EXPECT_NEAR(fusion::measurementValue(rvlv.kind, rvlv.sets[0]), 90.0, 1e-5);

    const auto fromMarkups = io::readMeasurementMarkups(markups);
    ASSERT_EQ(fromMarkups.size(), 2u);
    EXPECT_EQ(fromMarkups[0].sets.size(), 2u);
    EXPECT_EQ(fromMarkups[0].sets[1].points, lv.sets[1].points);

    // The capture at frame 1: the line of that frame, yellow at its midpoint; not frame 0's.
    const fusion::RgbaImage picture = io::readPng(capture);
    const auto yellowNear = [&](const dvec3& world) {
        const dvec2 p = g.pixelAt(world) + dvec2(axialRect.origin.x, Window.y - (axialRect.origin.y + axialRect.size.y));
        int n = 0;
        for (int y = int(p.y) - 1; y <= int(p.y) + 1; ++y)
            for (int x = int(p.x) - 1; x <= int(p.x) + 1; ++x) {
                const std::uint8_t* c = picture.at(x, y);
                const auto& m = annotations::MeasurementColour;
                n += std::max({std::abs(c[0] - m[0]), std::abs(c[1] - m[1]), std::abs(c[2] - m[2])}) <= 40;
            }
        return n;
    };
    EXPECT_GE(yellowNear(0.5 * (a1 + b1)), 1) << "frame 1's line";
    EXPECT_EQ(yellowNear(a0 + dvec3(2, 0, 0)), 0) << "frame 0's line is not shown at frame 1";

    const auto outside = view(setUp + "measure X line -5 -5 10 10; quit");
    EXPECT_EQ(outside.exitCode, 2) << outside.output;
    EXPECT_NE(outside.output.find("is in no view"), std::string::npos) << outside.output;
}
