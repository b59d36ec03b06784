// The demo data on disk: the phantom scene reads back with its modalities, frame counts,
// geometry and per-phase registration; planes simulated from a real ACDC cine read back on their
// poses and match the MR there, and not 5 mm off.
#include "support/TestData.h"

#include "fusion/SceneFrame.h"
#include "io/scene/PhantomScene.h"
#include "io/scene/SceneFile.h"
#include "io/VolumeReader.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::fusion;
namespace fs = std::filesystem;

namespace {

io::PhantomSceneOptions smallOptions() {
    io::PhantomSceneOptions o;
    o.mr.size = 32;
    o.mr.phases = 8;
    o.apicalFrames = 12;
    o.shortAxisFrames = 10;
    o.planeSizePixels = 96;
    o.planePixelMm = 1.2;
    o.volume.size = 24;
    o.volume.spacingMm = 5.0;
    return o;
}

// Pixel (i, j) of a plane read back: where its geometry puts it against where the pose does.
double placementErrorMm(const VolumeSequence& plane, const PlanePose& pose) {
    const dmat4 worldFromIndex = plane.geometry.worldFromIndex();
    double worst = 0.0;
    for (ivec2 p : {ivec2(0, 0), ivec2(pose.size.x - 1, 0), ivec2(0, pose.size.y - 1), ivec2(pose.size - 1)})
        worst = std::max(worst, glm::length(transformPoint(worldFromIndex, dvec3(p, 0.0)) - pose.pixelCentre(p.x, p.y)));
    return worst;
}

}  // namespace

TEST(PhantomScene, WrittenSceneReadsBackWithItsModalitiesAndRegistration) {
    const fs::path dir = test::scratchDir("phantom-scene");
    const io::PhantomSceneOptions o = smallOptions();
    std::vector<double> fractions;
    const io::PhantomSceneFiles files =
        io::writePhantomScene(dir, o, [&](double f, std::string_view) { fractions.push_back(f); });
    for (const fs::path& f : {files.scene, files.mr, files.apical, files.shortAxis, files.volume, files.poses})
        EXPECT_TRUE(fs::exists(f)) << f;
    ASSERT_FALSE(fractions.empty());
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    EXPECT_EQ(fractions.back(), 1.0);

    const Scene s = io::readScene(files.scene);
    ASSERT_EQ(s.volumes.size(), 2u);
    ASSERT_EQ(s.planes.size(), 2u);
    EXPECT_EQ(s.volumes[0].sequence->frameCount(), 8u);   // MR
    EXPECT_EQ(s.volumes[0].sequence->geometry.dims, ivec3(32));
    EXPECT_EQ(s.volumes[1].sequence->frameCount(), 13u);  // 3D ultrasound
    EXPECT_EQ(s.volumes[1].sequence->geometry.dims, ivec3(24));
    EXPECT_EQ(s.planes[0].images->frameCount(), 12u);     // apical four-chamber
    EXPECT_EQ(s.planes[1].images->frameCount(), 10u);     // short axis
    EXPECT_TRUE(s.planes[0].images->isPlanar());
    EXPECT_TRUE(s.volumes[0].registration.isIdentity());

    // The 3D ultrasound's registration is the known probe motion, per frame phase.
    const Registration& reg = s.volumes[1].registration;
    ASSERT_EQ(reg.referenceFromModality.size(), 13u);
    for (std::size_t k = 0; k < 13; ++k) {
        EXPECT_NEAR(reg.phases[k], double(k) / 13.0, 1e-15);
        const dmat4 truth = phantomProbeMotion(double(k) / 13.0);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) EXPECT_EQ(reg.referenceFromModality[k][c][r], truth[c][r]);
    }

    // The planes sit on their poses (NIfTI keeps geometry in float: micrometres).
    EXPECT_LT(placementErrorMm(*s.planes[0].images, phantomApicalFourChamber(o.planePixelMm, o.planeSizePixels).pose), 1e-3);
    EXPECT_LT(placementErrorMm(*s.planes[1].images, phantomShortAxis(o.planePixelMm, o.planeSizePixels).pose), 1e-3);
    // ... and the ground-truth poses file says the same.
    const std::vector<io::NamedPlanePose> poses = io::readPlanePoses(files.poses);
    ASSERT_EQ(poses.size(), 2u);
    EXPECT_EQ(poses[0].name, "apical-4-chamber");
    EXPECT_LT(placementErrorMm(*s.planes[0].images, poses[0].pose), 1e-3);

    // frameAt places the 3D ultrasound onto the MR: at a frame's phase, the texture of the
    // probe-space voxel lands where the probe motion says.
    const SceneFrame frame = frameAt(s, 3.0 / 13.0);
    ASSERT_EQ(frame.volumes.size(), 2u);
    const VolumeSequence& us = *s.volumes[1].sequence;
    const dvec3 voxelWorld = transformPoint(us.geometry.worldFromIndex(), dvec3(12, 12, 12));
    const dvec3 inReference = transformPoint(phantomProbeMotion(3.0 / 13.0), voxelWorld);
    const dvec3 tex = transformPoint(frame.volumes[1].textureFromWorld, inReference);
    EXPECT_LT(glm::length(tex - (dvec3(12.0) + 0.5) / 24.0), 1e-6);
}

TEST(PhantomScene, SimulatedPlanesFromAcdcMatchTheMrAtTheirPose) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    const fs::path mrFile = test::dataDir() / "mr-4d-acdc/patient001/patient001_4d.nii.gz";
    const fs::path dir = test::scratchDir("simulate-us-acdc");
    const io::SimulatedUltrasoundFiles files = io::simulateUltrasoundFromFile(mrFile, {}, dir, {false, 1, 0.6});
    ASSERT_EQ(files.planes.size(), 3u);

    const VolumeSequence mr = io::readVolumeSequence(mrFile);
    const TrilinearSampler sampleMr(mr);
    // The ground-truth tissue map: the MR at a point through the simulation's window and echo
    // model (blood dark, myocardium bright), before speckle.
    const UltrasoundSimulation sim;
    const auto [lo, hi] = simulationWindow(mr, sim);
    const auto tissue = [&, lo = lo, hi = hi](std::size_t f, const dvec3& w) {  // clang < 16: no binding captures
        const double m = sampleMr(f, w, std::nan(""));
        return std::isnan(m) ? m : echoTruth(sim, lo, hi, m);
    };
    const std::vector<io::NamedPlanePose> poses = io::readPlanePoses(files.poses);
    const Scene scene = io::readScene(files.scene);
    ASSERT_EQ(scene.planes.size(), 3u);
    for (std::size_t p = 0; p < 3; ++p) {
        const VolumeSequence& plane = *scene.planes[p].images;
        ASSERT_EQ(plane.frameCount(), mr.frameCount());
        EXPECT_EQ(plane.framePhases, mr.framePhases);
        EXPECT_LT(placementErrorMm(plane, poses[p].pose), 1e-3);
        const PlanePose& pose = poses[p].pose;
        const dmat4 worldFromIndex = plane.geometry.worldFromIndex();
        for (std::size_t f = 0; f < mr.frameCount(); f += 5) {
            // Pixels inside the fan and inside the MR, against the tissue map at the same world points
            // (the plane read back from its file, placed by its own geometry), and 5 mm off
            // in-plane.
            std::vector<double> simulated, atPose, offPose;
            for (int j = 0; j < pose.size.y; j += 2)
                for (int i = 0; i < pose.size.x; i += 2) {
                    const double v = plane.value(f, std::size_t(j) * pose.size.x + i);
                    if (v == 0.0) continue;
                    const dvec3 w = transformPoint(worldFromIndex, dvec3(i, j, 0));
                    const double m = tissue(f, w);
                    const double mOff = tissue(f, w + pose.uAxis * 5.0);
                    if (std::isnan(m) || std::isnan(mOff)) continue;
                    simulated.push_back(v);
                    atPose.push_back(m);
                    offPose.push_back(mOff);
                }
            ASSERT_GT(simulated.size(), 100u);
            const double at = normalizedCorrelation(simulated, atPose);
            const double off = normalizedCorrelation(simulated, offPose);
            EXPECT_GE(at, 0.95) << poses[p].name << " frame " << f;
            EXPECT_LT(off, at - 0.05) << poses[p].name << " frame " << f << ": " << at << " vs " << off;
        }
    }
}
