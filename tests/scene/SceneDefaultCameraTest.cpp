// A scene file without a "camera" opens with the default camera of its reference modality, by
// the same rule as that modality opened alone (fusion::defaultCamera): a stack of thick slices
// is seen along its slice axis, not from the anterior (which shows ACDC's 7 slices as a slab);
// a plane-only tracked sweep is seen face-on at its first frame, rows down.
#include "SceneTestFiles.h"
#include "support/DefaultSceneVolumes.h"
#include "support/TestData.h"

#include "fusion/DefaultScene.h"
#include "fusion/SceneFrame.h"
#include "io/VolumeReader.h"
#include "io/scene/SceneFile.h"

#include <gtest/gtest.h>

using namespace phasecast;
namespace fs = std::filesystem;

TEST(SceneDefaultCamera, AStackOfThickSlicesIsSeenAlongItsSliceAxis) {
    const fs::path dir = test::scratchDir("scene-default-camera");
    io::writeNifti(test::tinySequence(ivec3(12, 10, 5), 3, dvec3(1.5, 1.5, 8.0)), dir / "mr.nii.gz");
    test::writeTinyVolume(dir / "plane.nii.gz", ivec3(16, 12, 1), 3);
    test::writeText(dir / "scene.json", R"({"version": 2, "modalities": [
        {"kind": "volume", "source": "mr.nii.gz"},
        {"kind": "plane", "source": "plane.nii.gz", "pose": [[1,0,0,30],[0,1,0,0],[0,0,1,4],[0,0,0,1]]}]})");
    const fusion::Scene s = io::readScene(dir / "scene.json");
    const fusion::VolumeGeometry& g = s.volumes[0].sequence->geometry;
    const test::ScreenAxes seen = test::screenAxes(s.camera);
    // Along the slice axis of the grid's right-handed twin, rows down: as `render mr.nii.gz`.
    const double handedness = glm::determinant(g.direction) < 0.0 ? -1.0 : 1.0;
    EXPECT_GT(glm::dot(seen.forward, handedness * g.direction[2]), 1.0 - 1e-9);
    EXPECT_GT(glm::dot(seen.up, -g.direction[1]), 1.0 - 1e-9);
    const test::ScreenAxes alone = test::screenAxes(fusion::sceneForVolume(s.volumes[0].sequence).camera);
    EXPECT_LT(glm::distance(seen.forward, alone.forward), 1e-12);
    EXPECT_LT(glm::distance(seen.up, alone.up), 1e-12);
    // Fitted to both layers, as before.
    const auto [lo, hi] = s.worldBounds();
    EXPECT_LT(glm::distance(s.camera.target, 0.5 * (lo + hi)), 1e-9);
    EXPECT_GT(std::abs(transformPoint(s.planes[0].worldFromImage[0], dvec3(0.0)).x - s.camera.target.x), 1.0)
        << "the plane is away from the volume: the bounds are the scene's, not the volume's";
}

TEST(SceneDefaultCamera, AcdcWithAnEchoPlaneLooksAlongTheShortAxisStack) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    const fs::path dir = test::scratchDir("scene-default-camera-acdc");
    const fs::path data = test::dataDir();
    test::writeText(dir / "scene.json", R"({"format": "phasecast-scene", "version": 2, "modalities": [
        {"kind": "volume", "name": "MR", "source": ")" + (data / "mr-4d-acdc/patient001/patient001_4d.nii.gz").string() + R"("},
        {"kind": "plane", "name": "echo", "source": ")" + (data / "us-2d-echo/US-PAL-8-10x-echo.dcm").string() + R"(", "mmPerPixel": 0.3}]})");
    const fusion::Scene s = io::readScene(dir / "scene.json");
    const fusion::VolumeGeometry& g = s.volumes[0].sequence->geometry;
    ASSERT_EQ(g.dims.z, 7);
    ASSERT_LT(glm::determinant(g.direction), 0.0) << "ACDC's sforms are left-handed";
    const test::ScreenAxes seen = test::screenAxes(s.camera);
    EXPECT_GT(glm::dot(seen.forward, -g.direction[2]), 1.0 - 1e-9) << "along the slices, not across them";
    EXPECT_GT(glm::dot(seen.up, -g.direction[1]), 1.0 - 1e-9);
    const test::ScreenAxes alone = test::screenAxes(fusion::sceneForVolume(s.volumes[0].sequence).camera);
    EXPECT_LT(glm::distance(seen.forward, alone.forward), 1e-12);
}

TEST(SceneDefaultCamera, APlaneOnlyTrackedSweepIsSeenFaceOnAtItsFirstFrame) {
    PHASECAST_REQUIRE_DATA("us-tracked-plus/SpinePhantomFreehand.igs.mha");
    const fs::path data = test::dataDir() / "us-tracked-plus";
    const fs::path dir = test::scratchDir("scene-default-camera-sweep");
    test::writeText(dir / "scene.json", R"({"version": 2, "modalities": [
        {"kind": "plane", "source": ")" + (data / "SpinePhantomFreehand.igs.mha").string() + R"(", "poses": "tracked",
         "tracking": {"calibration": ")" + (data / "config" / "PlusDeviceSet_SpinePhantomFreehandReconstructionOnly.xml").string() + R"("}}]})");
    const fusion::Scene s = io::readScene(dir / "scene.json");
    ASSERT_EQ(s.planes.size(), 1u);
    // The first frame's image axes in the world, through its own pose (calibration included).
    const fusion::SceneFrame first = fusion::frameAt(s, s.planes[0].images->framePhases[0]);
    ASSERT_EQ(first.planes.at(0).frames.a, 0u);
    const dmat3 m(first.planes[0].worldFromTexture);
    const dvec3 columns = glm::normalize(m[0]), rows = glm::normalize(m[1]);
    const test::ScreenAxes seen = test::screenAxes(s.camera);
    EXPECT_GT(glm::dot(seen.up, -rows), 1.0 - 1e-9) << "rows down";
    EXPECT_LT(std::abs(glm::dot(seen.forward, columns)) + std::abs(glm::dot(seen.forward, rows)), 1e-9) << "face-on";
    // Columns right, as far as the calibration lets them: its image axes are 2.7 degrees off
    // square, and the screen's right is square to the rows.
    const double shear = glm::dot(columns, rows);
    ASSERT_LT(std::abs(shear), 0.1);
    EXPECT_NEAR(glm::dot(seen.right, columns), std::sqrt(1.0 - shear * shear), 1e-9) << "columns right";
}
