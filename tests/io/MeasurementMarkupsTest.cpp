// Measurements as 3D Slicer markups (.mrk.json Line and Angle): a file written by hand to
// Slicer's documented schema (markups-schema-v1.0.3: a RAS line, an LPS angle in micrometres,
// a point list and an unfinished line, both skipped) reads into LPS mm; ours (one for all
// phases, one per phase, an angle) read back exactly, with Slicer's measurements entry holding
// the value; malformed fields are named, and the bounds hold before anything is parsed.
#include "io/InputError.h"
#include "io/scene/MeasurementMarkups.h"
#include "support/TestData.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>

using namespace phasecast;
using fusion::Measurement;
using fusion::MeasurementKind;
namespace fs = std::filesystem;

namespace {

// As Slicer 5 saves a Line and an Angle (Markups module, Save), trimmed of display settings.
const char* SlicerFile = R"({
    "@schema": "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#",
    "markups": [
        {
            "type": "Line", "coordinateSystem": "RAS", "coordinateUnits": "mm", "locked": false,
            "fixedNumberOfControlPoints": false, "labelFormat": "%N-%d", "lastUsedControlPointNumber": 2,
            "controlPoints": [
                { "id": "1", "label": "L-1", "description": "", "associatedNodeID": "vtkMRMLScalarVolumeNode1",
                  "position": [-12.5, 40.25, 7.0], "orientation": [-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0],
                  "selected": true, "locked": false, "visibility": true, "positionStatus": "defined" },
                { "id": "2", "label": "L-2", "description": "", "associatedNodeID": "vtkMRMLScalarVolumeNode1",
                  "position": [-12.5, 0.25, 37.0], "orientation": [-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0],
                  "selected": true, "locked": false, "visibility": true, "positionStatus": "defined" }
            ],
            "measurements": [ { "name": "length", "enabled": true, "value": 50.0, "units": "mm", "printFormat": "%-#4.4g%s" } ],
            "display": { "visibility": true, "opacity": 1.0, "color": [0.4, 1.0, 1.0], "propertiesLabelVisibility": true }
        },
        { "type": "Fiducial", "coordinateSystem": "LPS", "controlPoints": [ { "label": "F-1", "position": [1, 2, 3] } ] },
        { "type": "Line", "coordinateSystem": "LPS", "controlPoints": [ { "label": "L-1", "position": [1, 2, 3] } ] },
        {
            "type": "Angle", "name": "apex", "coordinateSystem": "LPS", "coordinateUnits": "um",
            "controlPoints": [ { "label": "A-1", "position": [10000.0, 0.0, 0.0], "positionStatus": "defined" },
                               { "label": "A-2", "position": [0.0, 0.0, 0.0], "positionStatus": "defined" },
                               { "label": "A-3", "position": [0.0, 10000.0, 0.0], "positionStatus": "defined" } ],
            "measurements": [ { "name": "angle", "enabled": true, "value": 90.0, "units": "deg" } ]
        }
    ]
})";

fs::path write(const fs::path& file, const std::string& text) {
    std::ofstream(file) << text;
    return file;
}

std::string errorOf(const fs::path& file) {
    try {
        io::readMeasurementMarkups(file);
    } catch (const io::InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(MeasurementMarkups, ReadsALineAndAnAngleWrittenToSlicersSchema) {
    const fs::path dir = test::scratchDir("mrk-measure");
    const auto m = io::readMeasurementMarkups(write(dir / "slicer.mrk.json", SlicerFile));
    ASSERT_EQ(m.size(), 2u) << "the point list and the unfinished line are not measurements";
    EXPECT_EQ(m[0].kind, MeasurementKind::Distance);
    EXPECT_FALSE(m[0].perPhase);
    EXPECT_EQ(m[0].name, "L-1") << "a markup without a name is named as Slicer numbers it";
    // RAS: x and y flip sign.
    EXPECT_EQ(m[0].sets[0].points[0], dvec3(12.5, -40.25, 7.0));
    EXPECT_EQ(m[0].sets[0].points[1], dvec3(12.5, -0.25, 37.0));
    EXPECT_DOUBLE_EQ(fusion::measurementValue(m[0].kind, m[0].sets[0]), 50.0);
    EXPECT_EQ(m[1].name, "apex");
    EXPECT_EQ(m[1].kind, MeasurementKind::Angle);
    EXPECT_EQ(m[1].sets[0].points[0], dvec3(10.0, 0.0, 0.0)) << "10000 um are 10 mm";
    EXPECT_NEAR(fusion::measurementValue(m[1].kind, m[1].sets[0]), 90.0, 1e-12);
}

TEST(MeasurementMarkups, OursRoundTripAndCarrySlicersValues) {
    const fs::path dir = test::scratchDir("mrk-measure-roundtrip");
    const std::vector<Measurement> written = {
        {"LV", MeasurementKind::Distance, false, {{0.0, {{1.0 / 3.0, -2.0, 5.5}, {40.0, 2.0, -1e-5}}}}},
        {"LV diameter", MeasurementKind::Distance, true,
         {{0.0, {{0.0, 0.0, 0.0}, {0.0, 48.2, 0.0}}}, {0.35, {{0.0, 1.0, 0.0}, {0.0, 31.7, 0.0}}}, {2.0 / 3.0, {{0, 0, 0}, {3, 4, 0}}}}},
        {"apex", MeasurementKind::Angle, false, {{0.0, {{10.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {10.0, 10.0, 0.0}}}}},
    };
    const fs::path file = dir / "ours.mrk.json";
    io::writeMeasurementMarkups(written, file, io::Overwrite::No);
    const auto back = io::readMeasurementMarkups(file);
    ASSERT_EQ(back.size(), written.size());
    for (std::size_t i = 0; i < written.size(); ++i) {
        EXPECT_EQ(back[i].name, written[i].name);
        EXPECT_EQ(back[i].kind, written[i].kind);
        EXPECT_EQ(back[i].perPhase, written[i].perPhase);
        ASSERT_EQ(back[i].sets.size(), written[i].sets.size());
        for (std::size_t k = 0; k < written[i].sets.size(); ++k) {
            if (written[i].perPhase) EXPECT_EQ(back[i].sets[k].phase, written[i].sets[k].phase);
            EXPECT_EQ(back[i].sets[k].points, written[i].sets[k].points);
        }
    }
    // What Slicer reads: one markup per phase set, LPS, its measurement's value and unit.
    std::ifstream in(file);
    const nlohmann::json doc = nlohmann::json::parse(in);
    ASSERT_EQ(doc["markups"].size(), 5u);
    EXPECT_EQ(doc["markups"][0]["type"], "Line");
    EXPECT_EQ(doc["markups"][0]["coordinateSystem"], "LPS");
    EXPECT_EQ(doc["markups"][2]["name"], "LV diameter [phase 0.35]");
    EXPECT_EQ(doc["markups"][2]["controlPoints"][0]["description"], "phase 0.35");
    EXPECT_EQ(doc["markups"][2]["measurements"][0]["name"], "length");
    EXPECT_NEAR(doc["markups"][2]["measurements"][0]["value"].get<double>(), 30.7, 1e-12);
    EXPECT_EQ(doc["markups"][4]["type"], "Angle");
    EXPECT_EQ(doc["markups"][4]["measurements"][0]["units"], "deg");
    EXPECT_NEAR(doc["markups"][4]["measurements"][0]["value"].get<double>(), 45.0, 1e-12);
    EXPECT_THROW(io::writeMeasurementMarkups(written, file, io::Overwrite::No), std::exception) << "no silent overwrite";
}

TEST(MeasurementMarkups, MalformedFilesAreNamedAndBoundedBeforeParsing) {
    const fs::path dir = test::scratchDir("mrk-measure-bad");
    const auto line = [](const std::string& points, const std::string& extra = "") {
        return R"({"markups": [{"type": "Line")" + extra + R"(, "controlPoints": [)" + points + "]}]}";
    };
    EXPECT_NE(errorOf(write(dir / "3.mrk.json", line(R"({"position": [0,0,0]}, {"position": [1,0,0]}, {"position": [2,0,0]})"))).find("/markups/0/controlPoints"),
              std::string::npos);
    EXPECT_NE(errorOf(write(dir / "pos.mrk.json", line(R"({"position": [0,0]}, {"position": [1,0,0]})"))).find("/markups/0/controlPoints/0/position"),
              std::string::npos);
    EXPECT_NE(errorOf(write(dir / "sys.mrk.json", line(R"({"position": [0,0,0]}, {"position": [1,0,0]})", R"(, "coordinateSystem": "XYZ")"))).find("/markups/0/coordinateSystem"),
              std::string::npos);
    EXPECT_NE(errorOf(write(dir / "phase.mrk.json", line(R"({"position": [0,0,0]}, {"position": [1,0,0]})", R"(, "name": "LV [phase 1.5]")"))).find("/markups/0/name"),
              std::string::npos);
    EXPECT_NE(errorOf(write(dir / "none.mrk.json", R"({"other": 1})")).find("/markups"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "syntax.mrk.json", R"({"markups": [)")).find("line"), std::string::npos);
    // A huge file is refused from its size alone (a sparse file: nothing is read).
    const fs::path huge = write(dir / "huge.mrk.json", "{");
    fs::resize_file(huge, io::MaxMarkupsFileBytes + 1);
    EXPECT_NE(errorOf(huge).find("at most 16 MiB"), std::string::npos) << errorOf(huge);
}
