// Picture quality on real anatomy: an ACDC cine (1.56 mm in-plane, 10 mm slices: strongly
// anisotropic) shaded, cut open along a simulated plane, and as a MIP, each against the CPU
// reference (>= 40 dB, the render tier's bound), seen obliquely so that the normals of the thick
// slices matter. And the cut MR keeps the plane whole in front of it.
#include "support/GlFixture.h"
#include "support/ReferenceMatch.h"
#include "support/TestData.h"

#include "fusion/Clipping.h"
#include "fusion/DefaultScene.h"
#include "fusion/SimulatedUltrasound.h"
#include "io/scene/PhantomScene.h"
#include "io/VolumeReader.h"

using namespace phasecast;

namespace {
const ivec2 Size{96, 96};
class AcdcShading : public test::GlTest {};
}  // namespace

TEST_F(AcdcShading, ShadedCutAndProjectedMrMatchTheReference) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    auto mr = std::make_shared<fusion::VolumeSequence>(
        io::readVolumeSequence(test::dataDir() / "mr-4d-acdc/patient001/patient001_4d.nii.gz"));
    fusion::Scene scene = fusion::sceneForVolume(mr);
    scene.camera.orbit(40.0, -35.0);
    scene.camera.zoom(1.4);
    scene.volumes[0].shading.enabled = true;
    const fusion::RgbaImage shaded = test::expectReferenceMatch(scene, 0.0, Size, "acdc-shaded").gpu;

    // A plane across the slices through the centre, the MR cut open along it.
    const io::NamedPlanePose P = io::centralPlanePoses(*mr)[1];
    fusion::UltrasoundSimulation sim;
    sim.pose = P.pose;
    sim.sector = P.sector;
    fusion::PlaneLayer plane;
    plane.images = std::make_shared<fusion::VolumeSequence>(fusion::simulatePlane(*mr, sim));
    plane.opacity = 1.0;
    scene.planes.push_back(plane);
    scene.volumes[0].clipping.planes = {fusion::clipAlongPlane(scene, 0, 0.0, scene.camera.eye)};
    const test::MatchedPictures cut = test::expectReferenceMatch(scene, 0.0, Size, "acdc-cut");
    fusion::Scene planeAlone = scene;
    planeAlone.volumes[0].visible = false;
    const test::MatchedPictures alone = test::expectReferenceMatch(planeAlone, 0.0, Size, "acdc-plane-alone");
    // Wherever the plane alone shows (opaque, inside its scanned tissue), the cut scene shows it
    // unchanged: nothing of the MR lies in front of it.
    std::size_t shown = 0, covered = 0;
    for (std::size_t i = 0; i < alone.gpu.pixels.size(); i += 4) {
        if (alone.gpu.pixels[i] + alone.gpu.pixels[i + 1] + alone.gpu.pixels[i + 2] < 30) continue;  // background or dark echo
        ++shown;
        covered += std::abs(int(cut.gpu.pixels[i]) - int(alone.gpu.pixels[i])) > 2;
    }
    EXPECT_GT(shown, std::size_t(Size.x * Size.y / 20));
    EXPECT_LT(covered, shown / 50) << "the cut MR still covers the plane";

    scene.planes.clear();
    scene.volumes[0].clipping.planes.clear();
    scene.render.mode = fusion::RenderMode::MaximumIntensity;
    const fusion::RgbaImage mip = test::expectReferenceMatch(scene, 0.0, Size, "acdc-mip").gpu;
    EXPECT_LT(test::compareImages(shaded, mip).psnr, 30.0) << "the MIP looks like the composited picture";
}
