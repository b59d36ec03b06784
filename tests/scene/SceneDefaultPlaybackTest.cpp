// A scene file that states no heart rate plays its reference modality at the cycle its file
// gives (one clip per beat when that cycle is assumed), as the file opened alone does; a
// "bpm" in the scene is kept; data without timing keeps 60 bpm.
#include "SceneTestFiles.h"
#include "support/TestData.h"

#include "io/scene/SceneFile.h"

#include <gtest/gtest.h>

using namespace phasecast;
namespace fs = std::filesystem;

TEST(SceneDefaultPlayback, TheReferencesCycleUnlessTheSceneGivesAHeartRate) {
    const fs::path dir = test::scratchDir("scene-default-playback");
    fusion::VolumeSequence timed = test::tinySequence(ivec3(6, 5, 4), 5);
    timed.frameTimeMs = 160.0;  // 5 frames: an 800 ms clip, taken as one cycle
    io::writeNifti(timed, dir / "timed.nii.gz");
    test::writeTinyVolume(dir / "untimed.nii.gz", ivec3(6, 5, 4), 5);
    const auto scene = [&](const std::string& source, const std::string& playback) {
        test::writeText(dir / "scene.json", R"({"version": 2, "modalities": [{"kind": "volume", "source": ")" + source + R"("}])" +
                                                playback + "}");
        return io::readScene(dir / "scene.json");
    };
    EXPECT_NEAR(scene("timed.nii.gz", "").playback.bpm, 75.0, 1e-3);  // pixdim[4] is float32
    EXPECT_NEAR(scene("timed.nii.gz", R"(, "playback": {"speed": 2})").playback.bpm, 75.0, 1e-3);
    EXPECT_EQ(scene("timed.nii.gz", R"(, "playback": {"bpm": 72})").playback.bpm, 72.0);
    EXPECT_EQ(scene("untimed.nii.gz", "").playback.bpm, 60.0);
}
