// The info JSON: its stable keys and values for a file of known geometry, and the text form.
#include "TestImages.h"

#include "io/Describe.h"
#include "support/TestData.h"

using namespace phasecast;
using namespace phasecast::test;

TEST(Describe, ReportsGeometryFramesAndPhases) {
    const auto dir = scratchDir("describe");
    const dmat3 flipX(dvec3(-1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1));
    writeTestNrrd(markedGrid({5, 4, 3}, {0.5, 1.0, 2.0}, {10, 20, 30}, flipX, 4), dir / "cine.seq.nrrd");
    const auto j = io::describe(dir / "cine.seq.nrrd");
    EXPECT_EQ(j["infoVersion"], 1);
    EXPECT_EQ(j["format"], "NRRD");
    EXPECT_EQ(j["dims"], nlohmann::json({5, 4, 3}));
    EXPECT_EQ(j["frames"], 4);
    EXPECT_EQ(j["components"], 1);
    EXPECT_EQ(j["scalarType"], "int16");
    EXPECT_EQ(j["valueRange"], nlohmann::json({0.0, 4.0 + 30 + 200 + 3000}));
    EXPECT_EQ(j["spacing"], nlohmann::json({0.5, 1.0, 2.0}));
    EXPECT_EQ(j["origin"], nlohmann::json({10.0, 20.0, 30.0}));
    EXPECT_EQ(j["direction"][0], nlohmann::json({-1.0, 0.0, 0.0}));
    // x runs from 10 + 0.25 (edge of the first voxel) down to 10 - 4 * 0.5 - 0.25.
    EXPECT_NEAR(j["worldBounds"]["min"][0].get<double>(), 7.75, 1e-9);
    EXPECT_NEAR(j["worldBounds"]["max"][0].get<double>(), 10.25, 1e-9);
    EXPECT_EQ(j["framePhases"], nlohmann::json({0.0, 0.25, 0.5, 0.75}));
    EXPECT_EQ(j["phaseSource"], "evenly spaced over one cycle");
    EXPECT_TRUE(j["frameTimeMs"].is_null());
    EXPECT_FALSE(j.contains("tracked"));
    const std::string text = io::describeText(j);
    EXPECT_NE(text.find("5 4 3 voxels x 4 frame(s)"), std::string::npos) << text;
    EXPECT_NE(text.find("evenly spaced"), std::string::npos);
}
