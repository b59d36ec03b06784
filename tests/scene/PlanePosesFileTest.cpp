// Plane-pose files (how a user tells simulate-us where to cut): "centre" places the image
// middle, axes are normalized and orthogonalized, bad entries point at their JSON path, and
// the ground truth written beside simulated planes reads back to the same poses.
#include "SceneTestFiles.h"
#include "support/TestData.h"

#include "io/InputError.h"
#include "io/scene/PlanePosesFile.h"

#include <gtest/gtest.h>

using namespace phasecast;
namespace fs = std::filesystem;

TEST(PlanePosesFile, CentreAndAxesDefineThePose) {
    const fs::path dir = test::scratchDir("plane-poses");
    test::writeText(dir / "poses.json", R"({"planes": [
        {"name": "a", "centre": [10, 20, 30], "uAxis": [2, 0, 0], "vAxis": [1, 3, 0],
         "pixelSizeMm": [0.5, 0.25], "size": [101, 41], "sector": {"halfAngleDegrees": 30, "farMm": 80}},
        {"origin": [0, 0, 0], "uAxis": [0, 1, 0], "vAxis": [0, 0, 1]}]})");
    const std::vector<io::NamedPlanePose> planes = io::readPlanePoses(dir / "poses.json");
    ASSERT_EQ(planes.size(), 2u);
    const fusion::PlanePose& p = planes[0].pose;
    EXPECT_EQ(p.uAxis, dvec3(1, 0, 0));
    EXPECT_EQ(p.vAxis, dvec3(0, 1, 0));  // made orthogonal to u
    EXPECT_EQ(p.size, ivec2(101, 41));
    // The middle pixel (50, 20) sits at the centre.
    EXPECT_LT(glm::length(p.pixelCentre(50, 20) - dvec3(10, 20, 30)), 1e-12);
    EXPECT_EQ(planes[0].sector.halfAngleDegrees, 30.0);
    EXPECT_EQ(planes[0].sector.farMm, 80.0);
    EXPECT_EQ(planes[1].name, "plane2");
    EXPECT_EQ(planes[1].pose.origin, dvec3(0.0));

    io::writePlanePoses(planes, dir / "again.json");
    const std::vector<io::NamedPlanePose> back = io::readPlanePoses(dir / "again.json");
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].pose.origin, p.origin);
    EXPECT_EQ(back[0].pose.pixelSizeMm, p.pixelSizeMm);
    EXPECT_EQ(back[0].sector.farMm, 80.0);
}

TEST(PlanePosesFile, ErrorsPointAtTheEntry) {
    const fs::path dir = test::scratchDir("plane-poses-errors");
    const auto fieldOf = [&](const std::string& text) -> std::string {
        test::writeText(dir / "poses.json", text);
        try {
            io::readPlanePoses(dir / "poses.json");
        } catch (const io::InputError& e) {
            return e.field();
        }
        return "(no error)";
    };
    EXPECT_EQ(fieldOf(R"({"planes": [{"origin": [0,0,0]}, {"uAxis": [1,0,0]}]})"), "/planes/1");
    EXPECT_EQ(fieldOf(R"({"planes": [{"centre": [0,0,0], "uAxis": [1,0,0], "vAxis": [2,0,0]}]})"), "/planes/0/vAxis");
    EXPECT_EQ(fieldOf(R"({"planes": [{"centre": [0,0,0], "size": [10.5, 4]}]})"), "/planes/0/size");
    EXPECT_EQ(fieldOf(R"({"planes": [{"centre": [0,0,0], "name": "a/b"}]})"), "/planes/0/name");
    EXPECT_EQ(fieldOf(R"({"planes": [{"centre": [0,0,0], "sector": {"halfAngle": 3}}]})"), "/planes/0/sector/halfAngle");
    EXPECT_EQ(fieldOf(R"({"plane": []})"), "/planes");
}
