// The registration check on real anatomy: a plane simulated from an ACDC cine at a known pose
// (no speckle) is the ground truth; the `plane:0` view reslices the MR exactly on that plane's
// pose at each phase. The MR section the view shows must correlate >= 0.95 with the simulated
// ultrasound pixel for pixel; with the plane registered 5 mm off its pose, clearly less. With
// the plane drawn opaque, the view shows the ultrasound frame itself.
#include "support/GlFixture.h"
#include "support/TestData.h"

#include "fusion/SceneFrame.h"
#include "fusion/SimulatedUltrasound.h"
#include "io/scene/PhantomScene.h"
#include "io/VolumeReader.h"
#include "render/GpuScene.h"
#include "render/LayoutRenderer.h"

#include <cmath>

using namespace phasecast;

namespace {

class PlaneViewAcdc : public test::GlTest {
protected:
    // The view is drawn at the ultrasound frame's own pixel grid (one view pixel per frame
    // pixel), so view pixel (x, y) shows the world point of frame pixel (x, y) and the ground
    // truth is that pixel of the simulated frame. Pixels near the fan's edge and outside the MR
    // are left out.
    static double correlationWithTruth(const fusion::RgbaImage& view, const fusion::VolumeSequence& us, std::size_t frame,
                                       const fusion::UltrasoundSimulation& sim) {
        std::vector<double> shown, truth;
        const int w = us.geometry.dims.x, h = us.geometry.dims.y;
        const auto* pixels = reinterpret_cast<const std::uint8_t*>(us.frames[frame]->data());
        for (int y = 2; y < h - 2; ++y)
            for (int x = 2; x < w - 2; ++x) {
                bool inside = true;
                for (int dy = -2; dy <= 2 && inside; ++dy)
                    for (int dx = -2; dx <= 2 && inside; ++dx)
                        inside = sim.sector.contains(sim.pose, x + dx, y + dy) && pixels[std::size_t(y + dy) * w + x + dx] > 1;
                if (!inside) continue;
                shown.push_back(view.at(x, y)[0]);
                truth.push_back(pixels[std::size_t(y) * w + x]);
            }
        EXPECT_GT(shown.size(), 2000u) << "too few plane pixels compared";
        return fusion::normalizedCorrelation(shown, truth);
    }
};

}  // namespace

TEST_F(PlaneViewAcdc, MrSectionMatchesTheSimulatedPlaneAtItsPoseAndNot5mmOff) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    auto mr = std::make_shared<fusion::VolumeSequence>(
        io::readVolumeSequence(test::dataDir() / "mr-4d-acdc/patient001/patient001_4d.nii.gz"));
    // A long-axis plane through the centre: it crosses the 10 mm slices, so that 5 mm along its
    // normal moves across the fine in-plane grid.
    const std::vector<io::NamedPlanePose> poses = io::centralPlanePoses(*mr);
    ASSERT_GE(poses.size(), 2u);
    fusion::UltrasoundSimulation sim;
    sim.pose = poses[1].pose;
    sim.sector = poses[1].sector;
    sim.speckle.enabled = false;
    // The plane view shows the MR section in gray: the plane is simulated with the MR's own
    // contrast (no echo remapping of blood and tissue), so that at its pose it is that section.
    sim.echo = fusion::EchoModel::sourceContrast();
    auto us = std::make_shared<fusion::VolumeSequence>(fusion::simulatePlane(*mr, sim));

    fusion::Scene scene;
    fusion::VolumeLayer mrLayer;
    mrLayer.sequence = mr;
    scene.volumes.push_back(mrLayer);
    fusion::PlaneLayer plane;
    plane.images = us;
    scene.planes.push_back(plane);
    scene.workspace.crosshair = false;
    scene.workspace.intersectionLines = false;
    // The MR section alone first: the plane drawn at opacity 0 (alpha blend).
    fusion::editPlaneStyle(scene.workspace, 0).opacity = 0.0;
    fusion::ViewState view;
    view.spec = {fusion::ViewKind::Plane, 0};

    render::GpuScene gpu;
    gpu.sync(scene);
    render::LayoutRenderer renderer;
    const ivec2 size = sim.pose.size;
    const std::size_t es = std::size_t(std::max(mr->endSystoleFrame, 0));
    for (std::size_t k : {std::size_t(0), es, mr->frameCount() / 2}) {
        const double phi = mr->framePhases[k];
        scene.planes[0].worldFromImage.clear();
        const double atPose = correlationWithTruth(renderer.renderSingle(scene, fusion::frameAt(scene, phi), gpu, view, size),
                                                   *us, k, sim);
        scene.planes[0].worldFromImage = {glm::translate(dmat4(1.0), sim.pose.normal() * 5.0)};
        const double off = correlationWithTruth(renderer.renderSingle(scene, fusion::frameAt(scene, phi), gpu, view, size),
                                                *us, k, sim);
        std::printf("[ CORR     ] frame %zu: plane view at pose %.3f, 5 mm off %.3f\n", k, atPose, off);
        EXPECT_GE(atPose, 0.95) << "frame " << k;
        // As in AlignmentTest: anatomy is smooth, so "clearly lower" is measured on what is
        // left unexplained, at least ten times the mismatch at the pose.
        EXPECT_LT(off, atPose - 0.03) << "frame " << k;
        EXPECT_GT(1.0 - off, 10.0 * (1.0 - atPose)) << "frame " << k;
    }

    // Opaque, the plane itself is what the view shows: its gray texels, pixel for pixel.
    scene.planes[0].worldFromImage.clear();
    fusion::editPlaneStyle(scene.workspace, 0).opacity = 1.0;
    const fusion::RgbaImage opaque = renderer.renderSingle(scene, fusion::frameAt(scene, 0.0), gpu, view, size);
    const double shownUs = correlationWithTruth(opaque, *us, 0, sim);
    EXPECT_GE(shownUs, 0.999) << "the opaque plane view is not the ultrasound frame";
}
