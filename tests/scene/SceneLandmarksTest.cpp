// Landmark pairs with their phase in scene files: they survive a save and load exactly, files
// without them load as before, and a pair naming no modality of the scene is refused at its
// JSON pointer.
#include "SceneTestFiles.h"
#include "support/TestData.h"

#include "io/InputError.h"
#include "io/scene/SceneFile.h"
#include "io/VolumeReader.h"

#include <gtest/gtest.h>

using namespace phasecast;
namespace fs = std::filesystem;

namespace {

fusion::Scene twoVolumeScene(const fs::path& dir) {
    const fs::path file = test::writeTinyVolume(dir / "mr.nii.gz", ivec3(6, 5, 4), 3);
    auto seq = std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(file));
    fusion::Scene s;
    for (const char* name : {"mr", "us3d"}) {
        fusion::VolumeLayer l;
        l.name = name;
        l.source = fs::absolute(file).string();
        l.sequence = seq;
        l.transferFunction = fusion::TransferFunction::ultrasound(0.0, 100.0);
        s.volumes.push_back(l);
    }
    return s;
}

}  // namespace

TEST(SceneLandmarks, PairsWithTheirPhaseRoundTrip) {
    const fs::path dir = test::scratchDir("scene-landmarks");
    fusion::Scene s = twoVolumeScene(dir);
    s.landmarks = {{"us3d", 0.0, {1.0 / 3.0, -2.0, 5.5}, {0.25, 7.0, -1e-5}, false},
                   {"us3d", 0.6, {10.0, 20.0, 30.0}, {11.0, 19.0, 31.0}, true}};
    io::writeScene(s, dir / "scene.json");
    const fusion::Scene back = io::readScene(dir / "scene.json");
    ASSERT_EQ(back.landmarks.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(back.landmarks[i].modality, s.landmarks[i].modality);
        EXPECT_EQ(back.landmarks[i].phase, s.landmarks[i].phase);
        EXPECT_EQ(back.landmarks[i].reference, s.landmarks[i].reference);
        EXPECT_EQ(back.landmarks[i].moving, s.landmarks[i].moving);
        EXPECT_EQ(back.landmarks[i].target, s.landmarks[i].target);
    }
    // Without landmarks the key is not written, and such a file (as older ones) loads.
    s.landmarks.clear();
    const std::string text = io::sceneToJsonText(s, dir / "plain.json");
    EXPECT_EQ(text.find("landmarks"), std::string::npos);
    io::writeScene(s, dir / "plain.json");
    EXPECT_TRUE(io::readScene(dir / "plain.json").landmarks.empty());
}

TEST(SceneLandmarks, APairOfAnUnknownModalityIsRefusedAtItsPointer) {
    const fs::path dir = test::scratchDir("scene-landmarks-bad");
    fusion::Scene s = twoVolumeScene(dir);
    s.landmarks = {{"us3d", 0.1, {0, 0, 0}, {1, 1, 1}, false}, {"mr", 0.2, {0, 0, 0}, {1, 1, 1}, false}};
    io::writeScene(s, dir / "scene.json");
    try {
        io::readScene(dir / "scene.json");
        FAIL() << "a pair on the reference itself names no modality to register";
    } catch (const io::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/landmarks/1/modality"), std::string::npos) << e.what();
    }
}
