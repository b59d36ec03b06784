// The viewer's issue-11 actions under Xvfb: `add` puts an ultrasound cine into the open MR scene
// (with its fan detected) instead of replacing the scene, and `register` runs the same per-phase
// registration as `phasecast register`, bringing a plane shown 5 mm and 4 degrees off back to
// its true pose in the saved session.
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "fusion/registration/IntensityRegistration.h"
#include "fusion/registration/SimulatedTrials.h"
#include "io/scene/PlanePosesFile.h"
#include "io/scene/SceneFile.h"
#include "io/VolumeReader.h"

#include <gtest/gtest.h>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

test::CommandResult view(const fs::path& file, const std::string& script) {
    return test::runPhasecast("view " + quoted(file.string()) + " --size 96x72 --script " + quoted(script));
}

}  // namespace

TEST(RegisterViewer, AddAPlaneToTheOpenMrAndRegisterItFromTheViewer) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient030/patient030_4d.nii.gz");
    const fs::path dir = test::scratchDir("viewer-register");
    const fs::path mrFile = test::dataDir() / "mr-4d-acdc/patient030/patient030_4d.nii.gz";
    const fusion::VolumeSequence mr = io::readVolumeSequence(mrFile);
    const fusion::UltrasoundSimulation sim = fusion::obliqueTrialPlane(mr, 96.0, 1.0, 1);
    io::writePlanePoses({{"oblique", sim.pose, sim.sector}}, dir / "poses.json");
    ASSERT_EQ(test::runPhasecast("simulate-us " + quoted(mrFile.string()) + " --out " + quoted((dir / "sim").string()) +
                                 " --poses " + quoted((dir / "poses.json").string()))
                  .exitCode,
              0);

    // add: the MR alone, then the plane cine added to it.
    const auto added = view(mrFile, "pause; add " + (dir / "sim" / "us-oblique.nii.gz").string() + "; save " +
                                        (dir / "added.json").string() + "; quit");
    ASSERT_EQ(added.exitCode, 0) << added.output;
    const fusion::Scene withPlane = io::readScene(dir / "added.json");
    ASSERT_EQ(withPlane.volumes.size(), 1u);
    ASSERT_EQ(withPlane.planes.size(), 1u);
    EXPECT_EQ(withPlane.planes[0].name, "us-oblique");
    EXPECT_EQ(withPlane.planes[0].sector, fusion::SectorMode::Fan);  // detected from the cine
    EXPECT_NEAR(withPlane.planes[0].fan.halfAngleDegrees, sim.sector.halfAngleDegrees, 2.0);

    // register: the plane shown off its pose comes back.
    fusion::Scene off = io::readScene(dir / "sim" / "scene.json");
    fusion::TrialOptions offset;
    offset.minMm = offset.maxMm = 5.0;
    offset.minDegrees = offset.maxDegrees = 4.0;
    const dvec3 centre = sim.pose.pixelCentre(sim.pose.size.x / 2, sim.pose.size.y / 2);
    off.planes.at(0).registration = {{0.0}, {fusion::randomRigidOffset(9, centre, offset)}};
    io::writeScene(off, dir / "off.json");
    const auto registered = view(dir / "off.json", "pause; register 1; save " + (dir / "registered.json").string() + "; quit");
    ASSERT_EQ(registered.exitCode, 0) << registered.output;
    const fusion::Scene back = io::readScene(dir / "registered.json");
    const fusion::Registration& reg = back.planes.at(0).registration;
    ASSERT_EQ(reg.referenceFromModality.size(), mr.frameCount());
    std::vector<dvec3> fan;
    for (int y = 0; y < sim.pose.size.y; y += 8)
        for (int x = 0; x < sim.pose.size.x; x += 8)
            if (sim.sector.contains(sim.pose, x, y)) fan.push_back(sim.pose.pixelCentre(x, y));
    for (std::size_t k = 0; k < reg.referenceFromModality.size(); k += 7) {
        const fusion::PoseDifference e = fusion::poseDifference(reg.referenceFromModality[k], dmat4(1.0), fan);
        EXPECT_LT(e.rmsMm, 1.0) << "phase key " << k;
        EXPECT_LT(e.degrees, 1.0) << "phase key " << k;
    }
    EXPECT_EQ(view(dir / "off.json", "pause; register 0; quit").exitCode, 2) << "the reference does not move";
}
