// Measurements in scene files: a malformed one is refused at its JSON pointer (exit 3 through
// InputError), and files without them load with none and are written without the key.
#include "SceneTestFiles.h"
#include "support/TestData.h"

#include "io/InputError.h"
#include "io/scene/SceneFile.h"
#include "io/VolumeReader.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>

using namespace phasecast;
namespace fs = std::filesystem;

namespace {

fusion::Scene oneVolumeScene(const fs::path& dir) {
    const fs::path file = test::writeTinyVolume(dir / "mr.nii.gz", ivec3(6, 5, 4), 3);
    fusion::Scene s;
    fusion::VolumeLayer l;
    l.name = "mr";
    l.source = fs::absolute(file).string();
    l.sequence = std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(file));
    l.transferFunction = fusion::TransferFunction::ultrasound(0.0, 100.0);
    s.volumes.push_back(l);
    return s;
}

std::string errorOf(const fs::path& dir, const fusion::Scene& s, const std::string& name, const nlohmann::json& measurements) {
    nlohmann::json doc = nlohmann::json::parse(io::sceneToJsonText(s, dir / name));
    doc["measurements"] = measurements;
    std::ofstream(dir / name) << doc.dump();
    try {
        io::readScene(dir / name);
    } catch (const io::InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(SceneMeasurements, MalformedOnesAreRefusedAtTheirPointer) {
    const fs::path dir = test::scratchDir("scene-measurements");
    fusion::Scene s = oneVolumeScene(dir);
    EXPECT_EQ(io::sceneToJsonText(s, dir / "plain.json").find("measurements"), std::string::npos);
    io::writeScene(s, dir / "plain.json");
    EXPECT_TRUE(io::readScene(dir / "plain.json").measurements.empty());

    using J = nlohmann::json;
    const J p0 = J::array({0, 0, 0}), p1 = J::array({1, 0, 0}), p2 = J::array({0, 1, 0});
    const auto has = [](const std::string& error, const std::string& what) {
        EXPECT_NE(error.find(what), std::string::npos) << error;
    };
    has(errorOf(dir, s, "a.json", J::array({{{"name", "LV"}, {"kind", "distance"}, {"points", J::array({p0})}}})),
        "/measurements/0/points");
    has(errorOf(dir, s, "b.json", J::array({{{"name", "LV"}, {"kind", "length"}, {"points", J::array({p0, p1})}}})),
        "/measurements/0/kind");
    has(errorOf(dir, s, "c.json", J::array({{{"kind", "distance"}, {"points", J::array({p0, p1})}}})), "/measurements/0/name");
    has(errorOf(dir, s, "d.json", J::array({{{"name", "A"}, {"kind", "angle"}, {"points", J::array({p0, p1, p2})}},
                                             {{"name", "LV"}, {"kind", "distance"}, {"points", J::array({p0, p1})},
                                              {"phases", J::array()}}})),
        "/measurements/1/points");
    const J set = {{"phase", 0.5}, {"points", J::array({p0, p1})}};
    has(errorOf(dir, s, "e.json", J::array({{{"name", "LV"}, {"kind", "distance"}, {"phases", J::array({set, set})}}})),
        "phases must be distinct and ascending");
    has(errorOf(dir, s, "f.json", J::array({{{"name", "LV"}, {"kind", "distance"}, {"phases", J::array({{{"points", J::array({p0, p1})}}})}}})),
        "/measurements/0/phases/0/phase");
    has(errorOf(dir, s, "g.json", J::array({{{"name", "A"}, {"kind", "angle"}, {"points", J::array({p0, p0, p1})}}})),
        "vertex");
    has(errorOf(dir, s, "h.json", J::array({{{"name", "LV"}, {"kind", "distance"}, {"points", J::array({p0, p1})}, {"colour", 1}}})),
        "/measurements/0/colour");
}
