// A plane's explicit fan sector in the scene file: read, written back, and refused when wrong.
#include "support/TestData.h"

#include "fusion/Phantom.h"
#include "io/InputError.h"
#include "io/nifti/NiftiWriter.h"
#include "io/scene/SceneFile.h"

#include <fstream>

using namespace phasecast;

namespace {
std::filesystem::path writeScene(const std::filesystem::path& dir, const std::string& sector) {
    fusion::PhantomOptions o;
    o.size = 8;
    o.phases = 2;
    io::writeNifti(fusion::makeHeartPhantom(o), dir / "mr.nii.gz");
    fusion::VolumeSequence plane = fusion::makeHeartPhantom(o);
    plane.geometry.dims = {16, 32, 1};
    plane.frames.clear();
    for (int k = 0; k < 2; ++k) plane.frames.push_back(std::make_shared<std::vector<std::byte>>(16 * 32 * 2, std::byte(7)));
    io::writeNifti(plane, dir / "us.nii.gz");
    std::ofstream(dir / "scene.json") << R"({"format": "phasecast-scene", "version": 1, "modalities": [
        {"kind": "volume", "source": "mr.nii.gz"},
        {"kind": "plane", "source": "us.nii.gz", )" << sector << "}]}";
    return dir / "scene.json";
}
}  // namespace

TEST(SectorFile, FanReadsAndRoundTrips) {
    const auto dir = test::scratchDir("sector-fan");
    const auto file = writeScene(dir, R"("sector": "fan", "fan": {"apexPixel": [8, 0], "halfAngleDegrees": 35, "nearMm": 2, "farMm": 60})");
    const fusion::Scene scene = io::readScene(file);
    ASSERT_EQ(scene.planes.size(), 1u);
    const fusion::PlaneLayer& p = scene.planes[0];
    EXPECT_EQ(p.sector, fusion::SectorMode::Fan);
    EXPECT_EQ(p.fan.apexPixel, dvec2(8, 0));
    EXPECT_EQ(p.fan.halfAngleDegrees, 35.0);
    EXPECT_EQ(p.fan.nearMm, 2.0);
    EXPECT_EQ(p.fan.farMm, 60.0);
    io::writeScene(scene, dir / "again.json");
    const fusion::Scene back = io::readScene(dir / "again.json");
    EXPECT_EQ(back.planes[0].sector, fusion::SectorMode::Fan);
    EXPECT_EQ(back.planes[0].fan.halfAngleDegrees, 35.0);
    EXPECT_EQ(back.planes[0].fan.farMm, 60.0);
}

TEST(SectorFile, BadFansPointAtTheirField) {
    const auto dir = test::scratchDir("sector-bad");
    const auto field = [&](const std::string& sector) {
        try {
            io::readScene(writeScene(dir, sector));
        } catch (const io::InputError& e) {
            return e.field();
        }
        return std::string("no error");
    };
    EXPECT_EQ(field(R"("sector": "fan")"), "/modalities/1/fan");
    EXPECT_EQ(field(R"("fan": {"halfAngleDegrees": 120})"), "/modalities/1/fan/halfAngleDegrees");
    EXPECT_EQ(field(R"("fan": {"nearMm": 50, "farMm": 40})"), "/modalities/1/fan/farMm");
    EXPECT_EQ(field(R"("fan": {"apexPixel": [1, 2, 3]})"), "/modalities/1/fan/apexPixel");
    EXPECT_EQ(field(R"("fan": {"angle": 3})"), "/modalities/1/fan/angle");
}
