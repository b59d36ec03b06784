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
#include <fstream>
#include <sstream>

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

// The measuring tool as a reader uses it, through the clicks of the window (the script's `click`
// and `hover` are the mouse's): key D, two clicks in the axial view make D1 at frame 1 (per phase
// by default), the line follows the mouse before the second click; at frame 2 two clicks add D1's
// set there, two more make D2 (D1 has its set at that frame), which undo takes back; D again is
// the angle tool, whose third point is clicked in the 3D view: the first opaque hit of the MR
// under that pixel. The session keeps the exact points, the CSV table has D1 at frames 1 and 2
// only and the angle at frame 2.
TEST(MeasurementViewer, TheMeasuringToolPlacesDistancesAndAnAnglePerPhaseByClicksWithUndo) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
    const fs::path dir = test::scratchDir("measuring-tool");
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
    const auto rects = render::layoutViewRects(fusion::LayoutKind::OneByTwo, Window);
    const render::ViewRect axialRect = rects.at(0), threeDRect = rects.at(1);
    const fusion::SliceGeometry g =
        fusion::sliceGeometry(scene, fusion::frameAt(scene, 0.0), {*fusion::ViewSpec::parse("axial")}, at, axialRect.size);
    const auto windowPixel = [&](const render::ViewRect& r, dvec2 local) {
        return dvec2(r.origin.x + local.x, Window.y - (r.origin.y + r.size.y) + local.y);
    };
    const auto pixelOf = [&](const dvec3& world) {
        const dvec2 p = windowPixel(axialRect, g.pixelAt(world));
        return number(p.x) + " " + number(p.y);
    };
    const dvec3 c = at.world;
    const dvec3 a0 = c + dvec3(-21.3, 2.1, 0), b0 = c + dvec3(19.7, 2.1, 0);  // 41.0 mm
    const dvec3 a1 = c + dvec3(-14.2, 2.1, 0), b1 = c + dvec3(13.3, -3.4, 0);
    const dvec3 arm0 = c + dvec3(15, 0, 0), vertex = c;
    const dvec2 centre3d = windowPixel(threeDRect, dvec2(threeDRect.size) * 0.5);
    const fs::path session = dir / "session.json", csv = dir / "table.csv", live = dir / "live.png";
    const auto run = view(setUp + "key d; click " + pixelOf(a0) + "; hover " + pixelOf(b0) + "; capture " + live.string() + "; click " +
                          pixelOf(b0) + "; frame 1; click " + pixelOf(a1) + "; click " + pixelOf(b1) + "; click " + pixelOf(a0) +
                          "; click " + pixelOf(b1) + "; undo; key d; click " + pixelOf(arm0) + "; click " + pixelOf(vertex) +
                          "; click " + number(centre3d.x) + " " + number(centre3d.y) + "; save " + session.string() +
                          "; measure-table " + csv.string() + "; quit");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("D1 41.0 mm at frame 1 of 4"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("undo: measure D2"), std::string::npos) << run.output;

    const fusion::Scene saved = io::readScene(session);
    ASSERT_EQ(saved.measurements.size(), 2u) << "D1 and A1; D2 undone";
    const fusion::Measurement& d1 = saved.measurements[0];
    EXPECT_EQ(d1.name, "D1");
    ASSERT_TRUE(d1.perPhase);
    ASSERT_EQ(d1.sets.size(), 2u);
    const auto& phases = saved.volumes[0].sequence->framePhases;
    EXPECT_EQ(d1.sets[0].phase, phases[0]);
    EXPECT_EQ(d1.sets[1].phase, phases[1]);
    const dvec3 truth[2][2] = {{a0, b0}, {a1, b1}};
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 2; ++i) EXPECT_LT(glm::length(d1.sets[k].points[i] - truth[k][i]), 1e-5) << "set " << k << " point " << i;
    const fusion::Measurement& a1m = saved.measurements[1];
    EXPECT_EQ(a1m.name, "A1");
    EXPECT_EQ(a1m.kind, fusion::MeasurementKind::Angle);
    ASSERT_EQ(a1m.sets.size(), 1u);
    EXPECT_EQ(a1m.sets[0].phase, phases[1]);
    EXPECT_LT(glm::length(a1m.sets[0].points[0] - arm0), 1e-5);
    EXPECT_LT(glm::length(a1m.sets[0].points[1] - vertex), 1e-5);
    // The 3D click: the MR's first opaque point under the view's centre, as pointOnData finds it.
    const auto hit = fusion::pointOnData(scene, fusion::frameAt(scene, phases[1]), scene.camera, std::nullopt, threeDRect.size,
                                         dvec2(threeDRect.size) * 0.5);
    ASSERT_TRUE(hit);
    EXPECT_LT(glm::length(a1m.sets[0].points[2] - *hit), 1e-3);

    // While the second point was not yet clicked, the line followed the mouse: yellow at its middle.
    const fusion::RgbaImage picture = io::readPng(live);
    const dvec2 middle = windowPixel(axialRect, g.pixelAt(0.5 * (a0 + b0)));
    int yellow = 0;
    for (int y = int(middle.y) - 1; y <= int(middle.y) + 1; ++y)
        for (int x = int(middle.x) - 1; x <= int(middle.x) + 1; ++x) {
            const std::uint8_t* p = picture.at(x, y);
            const auto& m = annotations::MeasurementColour;
            yellow += std::max({std::abs(p[0] - m[0]), std::abs(p[1] - m[1]), std::abs(p[2] - m[2])}) <= 40;
        }
    EXPECT_GE(yellow, 1) << "the live line in the capture before the second click";

    std::ifstream table(csv);
    std::vector<std::string> lines;
    for (std::string line; std::getline(table, line);) lines.push_back(line);
    ASSERT_EQ(lines.size(), 5u);
    EXPECT_EQ(lines[0], "frame,phase,event,D1 (mm),A1 (deg)");
    const auto cells = [](const std::string& line) {
        std::vector<std::string> out;
        std::stringstream in(line);
        for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
        if (!line.empty() && line.back() == ',') out.emplace_back();
        return out;
    };
    EXPECT_EQ(cells(lines[1]).at(3), "41.00");
    char d1At1[32];
    std::snprintf(d1At1, sizeof d1At1, "%.2f", glm::length(b1 - a1));
    EXPECT_EQ(cells(lines[2]).at(3), d1At1);
    EXPECT_EQ(cells(lines[3]).at(3), "") << "D1 not placed on frame 3";
    EXPECT_EQ(cells(lines[1]).at(4), "") << "A1 only at frame 2";
    EXPECT_NE(cells(lines[2]).at(4), "");
}
