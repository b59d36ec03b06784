// 3D Slicer markups (.mrk.json): a file written as Slicer writes it (schema v1.0.3, with the
// display block, an unplaced point and a RAS list) reads into LPS mm; our files read back the
// same; pairs form by label; bad fields are named.
#include "io/InputError.h"
#include "io/scene/SlicerMarkups.h"
#include "support/TestData.h"

#include <fstream>
#include <functional>

using namespace phasecast;

namespace {

// The shape of a Slicer 5 point-list file (Markups module, Save), trimmed of display settings
// that do not matter here.
const char* SlicerFile = R"({
    "@schema": "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#",
    "markups": [
        {
            "type": "Fiducial",
            "coordinateSystem": "LPS",
            "coordinateUnits": "mm",
            "locked": false,
            "fixedNumberOfControlPoints": false,
            "labelFormat": "%N-%d",
            "lastUsedControlPointNumber": 3,
            "controlPoints": [
                { "id": "1", "label": "apex", "description": "", "associatedNodeID": "vtkMRMLScalarVolumeNode1",
                  "position": [-12.5, 40.25, 7.0], "orientation": [-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0],
                  "selected": true, "locked": false, "visibility": true, "positionStatus": "defined" },
                { "id": "2", "label": "mitral", "description": "", "associatedNodeID": "",
                  "position": [3.0, -8.0, 22.5], "orientation": [-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0],
                  "selected": true, "locked": false, "visibility": true, "positionStatus": "defined" },
                { "id": "3", "label": "unplaced", "position": [0.0, 0.0, 0.0], "positionStatus": "undefined" }
            ],
            "measurements": [],
            "display": { "visibility": true, "opacity": 1.0, "color": [0.4, 1.0, 1.0], "glyphType": "Sphere3D" }
        },
        { "type": "Line", "coordinateSystem": "LPS", "controlPoints": [ { "label": "L-1", "position": [1, 2, 3] } ] },
        {
            "type": "Fiducial", "name": "us", "coordinateSystem": "RAS", "coordinateUnits": "um",
            "controlPoints": [ { "label": "mitral", "position": [1000.0, 2000.0, 3000.0] },
                               { "label": "apex", "position": [-4000.0, 5000.0, 6000.0] } ]
        }
    ]
})";

}  // namespace

TEST(SlicerMarkups, ReadsAFileWrittenToSlicersSchemaInLpsMillimetres) {
    const auto dir = test::scratchDir("mrk");
    std::ofstream(dir / "f.mrk.json") << SlicerFile;
    const auto lists = io::readSlicerMarkups(dir / "f.mrk.json");
    ASSERT_EQ(lists.size(), 2u);  // the Line is not a point list
    ASSERT_EQ(lists[0].points.size(), 2u);  // the unplaced point is left out
    EXPECT_EQ(lists[0].points[0].label, "apex");
    EXPECT_EQ(lists[0].points[0].lps, dvec3(-12.5, 40.25, 7.0));
    // RAS in micrometres: x and y flip sign, and 1000 um is 1 mm.
    EXPECT_EQ(lists[1].name, "us");
    EXPECT_EQ(lists[1].points[0].lps, dvec3(-1.0, -2.0, 3.0));
    EXPECT_EQ(lists[1].points[1].lps, dvec3(4.0, -5.0, 6.0));
    // Paired by label, in the reference's order.
    const io::LandmarkFile split = io::pairByLabel(lists[0], lists[1], dir / "f.mrk.json");
    EXPECT_TRUE(split.heldOut.a.empty());  // Slicer's own points have no held-out target
    const fusion::LandmarkPairs& pairs = split.fit;
    ASSERT_EQ(pairs.a.size(), 2u);
    EXPECT_EQ(pairs.a[1], dvec3(3.0, -8.0, 22.5));
    EXPECT_EQ(pairs.b[1], dvec3(-1.0, -2.0, 3.0));
    EXPECT_EQ(pairs.b[0], dvec3(4.0, -5.0, 6.0));
}

TEST(SlicerMarkups, WrittenFilesReadBackExactlyAndCarryTheSchema) {
    const auto dir = test::scratchDir("mrk-roundtrip");
    const std::vector<io::MarkupList> lists = {{"mr", {{"a", {1.0 / 3.0, -2.5, 1e-7}}, {"b", {100.25, 0.0, -40.0}}}},
                                               {"us", {{"a", {5.0, 6.0, 7.0}}}}};
    io::writeSlicerMarkups(lists, dir / "out.mrk.json", io::Overwrite::No);
    const auto back = io::readSlicerMarkups(dir / "out.mrk.json");
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].name, "mr");
    ASSERT_EQ(back[0].points.size(), 2u);
    EXPECT_EQ(back[0].points[0].lps, lists[0].points[0].lps);  // every digit
    EXPECT_EQ(back[0].points[1].label, "b");
    EXPECT_EQ(back[1].points[0].lps, dvec3(5.0, 6.0, 7.0));
    std::ifstream in(dir / "out.mrk.json");
    const std::string body((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(body.find("markups-schema-v1.0.3.json"), std::string::npos);
    EXPECT_NE(body.find("\"coordinateSystem\": \"LPS\""), std::string::npos) << body;
    EXPECT_THROW(io::writeSlicerMarkups(lists, dir / "out.mrk.json", io::Overwrite::No), io::OutputError);
}

// A held-out pair goes out as points whose description says so and comes back held out, in
// either list's order; the fitted pairs stay fitted.
TEST(SlicerMarkups, HeldOutTargetsReadBackHeldOut) {
    const auto dir = test::scratchDir("mrk-targets");
    const std::vector<io::MarkupList> lists = {{"mr", {{"1", {1, 2, 3}}, {"2", {4, 5, 6}, true}, {"3", {7, 8, 9}}}},
                                               {"us", {{"3", {-7, 8, 9}}, {"2", {-4, 5, 6}, true}, {"1", {-1, 2, 3}}}}};
    io::writeSlicerMarkups({lists[0]}, dir / "mr.mrk.json", io::Overwrite::No);
    io::writeSlicerMarkups({lists[1]}, dir / "us.mrk.json", io::Overwrite::No);
    const auto mr = io::readSlicerMarkups(dir / "mr.mrk.json"), us = io::readSlicerMarkups(dir / "us.mrk.json");
    ASSERT_EQ(mr.at(0).points.size(), 3u);
    EXPECT_FALSE(mr[0].points[0].target);
    EXPECT_TRUE(mr[0].points[1].target);
    EXPECT_TRUE(us.at(0).points[1].target);
    std::ifstream in(dir / "mr.mrk.json");
    const std::string body((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(body.find("\"description\": \"held-out target\""), std::string::npos) << body;
    const io::LandmarkFile pairs = io::pairByLabel(mr[0], us[0], dir / "us.mrk.json");
    ASSERT_EQ(pairs.fit.a.size(), 2u);
    ASSERT_EQ(pairs.heldOut.a.size(), 1u);
    EXPECT_EQ(pairs.heldOut.a[0], dvec3(4, 5, 6));
    EXPECT_EQ(pairs.heldOut.b[0], dvec3(-4, 5, 6));
    EXPECT_EQ(pairs.fit.a[1], dvec3(7, 8, 9));
    EXPECT_EQ(pairs.fit.b[1], dvec3(-7, 8, 9));
}

TEST(SlicerMarkups, BadFieldsAndMissingPartnersAreNamed) {
    const auto dir = test::scratchDir("mrk-bad");
    std::ofstream(dir / "sys.mrk.json") << R"({"@schema": "x", "markups": [{"type": "Fiducial", "coordinateSystem": "XYZ"}]})";
    try {
        io::readSlicerMarkups(dir / "sys.mrk.json");
        FAIL() << "an unknown coordinate system must be refused";
    } catch (const io::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/markups/0/coordinateSystem"), std::string::npos) << e.what();
    }
    std::ofstream(dir / "pos.mrk.json") << R"({"markups": [{"type": "Fiducial", "controlPoints": [{"label": "a", "position": [1, 2]}]}]})";
    EXPECT_THROW(io::readSlicerMarkups(dir / "pos.mrk.json"), io::InputError);
    const io::MarkupList mr{"mr", {{"a", {0, 0, 0}}, {"b", {1, 0, 0}}}}, us{"us", {{"a", {0, 0, 0}}}};
    try {
        io::pairByLabel(mr, us, dir / "us.mrk.json");
        FAIL() << "a label without a partner must be refused";
    } catch (const io::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("us.mrk.json"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("label b"), std::string::npos) << e.what();
    }
}

// Issue 24: two 300 000-point markups files ran for minutes. Every landmark file has one bound
// for its size (checked before reading) and one for its points (LandmarkFile.h).
TEST(SlicerMarkups, LandmarkFilesAreBoundedInPointsAndBytes) {
    const auto dir = test::scratchDir("markups-bounds");
    const auto refusal = [](const std::function<void()>& read) -> std::string {
        try {
            read();
        } catch (const io::InputError& e) {
            return e.what();
        }
        return "(accepted)";
    };
    const auto points = [](std::size_t n) {
        std::string list;
        for (std::size_t i = 0; i < n; ++i) list += (i ? "," : "") + std::string(R"({"label": ")") + std::to_string(i) + R"(", "position": [1, 2, 3]})";
        return R"({"markups": [{"type": "Fiducial", "controlPoints": [)" + list + "]}]}";
    };
    std::ofstream(dir / "most.mrk.json") << points(io::MaxLandmarkPoints);
    const auto most = io::readSlicerMarkups(dir / "most.mrk.json");
    ASSERT_EQ(most.size(), 1u);
    EXPECT_EQ(most[0].points.size(), io::MaxLandmarkPoints);
    // Pairing the largest lists by label is immediate (it was a scan per point).
    EXPECT_EQ(io::pairByLabel(most[0], most[0], dir / "most.mrk.json").fit.a.size(), io::MaxLandmarkPoints);

    std::ofstream(dir / "many.mrk.json") << points(io::MaxLandmarkPoints + 1);
    EXPECT_NE(refusal([&] { io::readSlicerMarkups(dir / "many.mrk.json"); }).find("/markups/0/controlPoints: at most 10000 control points"),
              std::string::npos);
    // Too large: refused from its size, before a byte is read (a sparse file of 17 MiB).
    std::ofstream(dir / "large.mrk.json").close();
    std::filesystem::resize_file(dir / "large.mrk.json", io::MaxLandmarkFileBytes + (1u << 20));
    EXPECT_NE(refusal([&] { io::readSlicerMarkups(dir / "large.mrk.json"); }).find("larger than 16 MiB"), std::string::npos);
    EXPECT_NE(refusal([&] { io::readLandmarkPairs(dir / "large.mrk.json"); }).find("larger than 16 MiB"), std::string::npos);
    // The text pairs share the point bound.
    std::string text;
    for (std::size_t i = 0; i <= io::MaxLandmarkPoints; ++i) text += "1 2 3 4 5 6\n";
    EXPECT_NE(refusal([&] { io::parseLandmarkPairs(text, dir / "pairs.txt"); }).find("more than 10000 pairs"), std::string::npos);
}
