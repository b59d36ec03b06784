// Measurements on the command line (issue 22): `render --markups` draws a Slicer file's lines
// and angles with their values in the pictures, each at the phases it was placed at (a per-phase
// line on its frame only, an angle for all phases on every frame), two files add up and a name
// in both is refused (exit 3); `export --markups` writes the scene's measurements as
// DIR/measurements.mrk.json that reads back exactly, with Slicer's value entry holding the known
// length: the phantom's LV cavity diameter at ED (fusion/Phantom.cpp: inner radius 20 mm).
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "annotations/MeasurementDrawing.h"
#include "io/scene/MeasurementMarkups.h"
#include "io/scene/SceneFile.h"
#include "io/video/PngWriter.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

// Pixels of `b` in the measurement colour (within 40 levels) where `a` is not.
int newMeasurementPixels(const fusion::RgbaImage& a, const fusion::RgbaImage& b) {
    const auto& m = annotations::MeasurementColour;
    const auto near = [&](const std::uint8_t* p) {
        return std::max({std::abs(p[0] - m[0]), std::abs(p[1] - m[1]), std::abs(p[2] - m[2])}) <= 40;
    };
    int n = 0;
    for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x) n += near(b.at(x, y)) && !near(a.at(x, y));
    return n;
}

}  // namespace

TEST(MeasurementCommand, RenderDrawsMarkupsAtTheirPhasesAndExportWritesThemForSlicer) {
    const fs::path dir = test::scratchDir("measurement-command");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted((dir / "ph").string()) + " --size 32 --phases 4").exitCode, 0);
    const std::string mr = quoted((dir / "ph" / "mr.nii.gz").string());
    // The phantom's LV: centre (8, 0, 0) mm, its short axis in the axial plane at 35 degrees.
    const dvec3 centre(8.0, 0.0, 0.0), axis(std::cos(glm::radians(35.0)), std::sin(glm::radians(35.0)), 0.0);
    const fusion::Measurement lv{"LV", fusion::MeasurementKind::Distance, true, {{0.0, {centre - 20.0 * axis, centre + 20.0 * axis}}}};
    const fusion::Measurement angle{"axes", fusion::MeasurementKind::Angle, false,
                                    {{0.0, {centre + dvec3(0, 0, 40), centre, centre + 40.0 * axis}}}};
    const fs::path lvFile = dir / "lv.mrk.json", angleFile = dir / "angle.mrk.json";
    io::writeMeasurementMarkups({lv}, lvFile, io::Overwrite::No);
    io::writeMeasurementMarkups({angle}, angleFile, io::Overwrite::No);

    const auto render = [&](const std::string& name, const std::string& markups) {
        const auto r = test::runPhasecast("render " + mr + " --out " + quoted((dir / name).string()) + " --size 256x256 --phases 0,1 --quiet" + markups);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return std::array<fusion::RgbaImage, 2>{io::readPng(dir / name / "phase_000.png"), io::readPng(dir / name / "phase_001.png")};
    };
    const auto plain = render("plain", "");
    const auto withLv = render("lv", " --markups " + quoted(lvFile.string()));
    const auto withBoth = render("both", " --markups " + quoted(lvFile.string()) + " --markups " + quoted(angleFile.string()));
    EXPECT_GE(newMeasurementPixels(plain[0], withLv[0]), 40) << "the LV line and its label at ED";
    EXPECT_EQ(newMeasurementPixels(plain[1], withLv[1]), 0) << "LV was placed at ED only";
    EXPECT_GE(newMeasurementPixels(plain[1], withBoth[1]), 40) << "the angle is for every phase";

    const auto twice = test::runPhasecast("render " + mr + " --out " + quoted((dir / "twice").string()) + " --markups " +
                                          quoted(lvFile.string()) + " --markups " + quoted(lvFile.string()));
    EXPECT_EQ(twice.exitCode, 3) << twice.output;
    EXPECT_NE(twice.output.find("found LV twice"), std::string::npos) << twice.output;
    EXPECT_NE(twice.output.find("lv.mrk.json"), std::string::npos) << "the error names the file: " << twice.output;

    const fs::path out = dir / "export";
    const auto exported = test::runPhasecast("export " + mr + " --out " + quoted(out.string()) + " --markups " + quoted(lvFile.string()) +
                                             " --markups " + quoted(angleFile.string()));
    ASSERT_EQ(exported.exitCode, 0) << exported.output;
    EXPECT_EQ(io::readMeasurementMarkups(out / "measurements.mrk.json"), (std::vector<fusion::Measurement>{lv, angle}));
    EXPECT_EQ(io::readScene(out / "scene.json").measurements, (std::vector<fusion::Measurement>{lv, angle}));
    const nlohmann::json slicer = nlohmann::json::parse(std::ifstream(out / "measurements.mrk.json"));
    ASSERT_EQ(slicer["markups"].size(), 2u);
    EXPECT_EQ(slicer["markups"][0]["type"], "Line");
    EXPECT_EQ(slicer["markups"][0]["name"], "LV [phase 0]");
    EXPECT_NEAR(slicer["markups"][0]["measurements"][0]["value"].get<double>(), 40.0, 1e-9) << "the LV cavity's diameter at ED";
    EXPECT_EQ(slicer["markups"][1]["type"], "Angle");
    EXPECT_NEAR(slicer["markups"][1]["measurements"][0]["value"].get<double>(), 90.0, 1e-9);
}
