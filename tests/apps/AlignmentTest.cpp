// Alignment on real anatomy, through the whole render path: a plane simulated from an ACDC
// cine at pose P (no speckle) and shown at P must match the MR's own section at P — the
// rendered pixel values against the ground-truth tissue map (the MR sampled at the world points
// those pixels show, through the simulation's window and echo model: blood dark, tissue bright),
// normalized correlation >= 0.95 — for every phase; shown 5 mm off, it must clearly not.
#include "support/GlFixture.h"
#include "support/TestData.h"

#include "fusion/PlaneTexels.h"
#include "fusion/SceneFrame.h"
#include "fusion/SimulatedUltrasound.h"
#include "io/scene/PhantomScene.h"
#include "io/VolumeReader.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

#include <cmath>

using namespace phasecast;

namespace {

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    const double n = double(a.size());
    double ma = 0, mb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
    ma /= n, mb /= n;
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

class Alignment : public test::GlTest {
protected:
    // Correlation between what the plane shows at each pixel and the MR at that pixel's world
    // point, at MR frame k, for the plane layer displaced by `shiftMm` along its normal.
    double showAndCompare(fusion::Scene& scene, const fusion::VolumeSequence& mr, std::size_t k, render::GpuScene& gpu,
                          render::RayCaster& caster, const fusion::UltrasoundSimulation& sim) {
        const auto [lo, hi] = fusion::simulationWindow(mr, sim);
        const ivec2 size{128, 128};
        const double phi = mr.framePhases[k];
        const fusion::SceneFrame frame = fusion::frameAt(scene, phi);
        const fusion::RgbaImage image = caster.render(scene, frame, gpu, size);
        const fusion::PlaneAtPhase& plane = frame.planes.at(0);
        const fusion::PlaneLayer& layer = scene.planes[plane.layer];
        const fusion::PlaneTexels texels = fusion::planeTexels(*layer.images, plane.frames.a, layer.sector);
        const dmat4 planeFromWorld = fusion::planeFromWorld(plane.worldFromTexture);
        const fusion::RayBasis basis = scene.camera.rayBasis(1.0);
        const fusion::TrilinearSampler sampleMr(mr);
        const int w = layer.images->geometry.dims.x, h = layer.images->geometry.dims.y;
        std::vector<double> shown, truth;
        for (int row = 0; row < size.y; ++row)
            for (int x = 0; x < size.x; ++x) {
                const int y = size.y - 1 - row;
                const dvec2 ndc((x + 0.5) / size.x * 2 - 1, (y + 0.5) / size.y * 2 - 1);
                const dvec3 dir = glm::normalize(basis.forward + ndc.x * basis.rightStep + ndc.y * basis.upStep);
                const dvec3 po = transformPoint(planeFromWorld, basis.eye), pd = transformVector(planeFromWorld, dir);
                const double t = -po.z / pd.z;
                const dvec2 uv = dvec2(po) + t * dvec2(pd);
                if (!(uv.x > 0.02 && uv.y > 0.02 && uv.x < 0.98 && uv.y < 0.98)) continue;
                // Only well inside the fan (its edge blends with the background).
                bool inside = true;
                const int cx = int(uv.x * w), cy = int(uv.y * h);
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx) {
                        const int xx = std::clamp(cx + dx, 0, w - 1), yy = std::clamp(cy + dy, 0, h - 1);
                        inside &= texels.inSector(xx, yy);
                    }
                if (!inside) continue;
                const double mrValue = sampleMr(k, basis.eye + t * dir, std::nan(""));
                if (!std::isfinite(mrValue)) continue;
                shown.push_back(image.at(x, row)[0]);
                truth.push_back(fusion::echoTruth(sim, lo, hi, mrValue));
            }
        EXPECT_GT(shown.size(), 1000u) << "too few plane pixels in view";
        return correlation(shown, truth);
    }
};

}  // namespace

TEST_F(Alignment, SimulatedAcdcPlaneMatchesTheMrSectionAtItsPoseForEveryPhase) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    auto mr = std::make_shared<fusion::VolumeSequence>(
        io::readVolumeSequence(test::dataDir() / "mr-4d-acdc/patient001/patient001_4d.nii.gz"));
    // A long-axis plane through the centre (it contains the 10 mm slice axis, so that a shift
    // along its normal moves across the fine 1.56 mm in-plane grid).
    const std::vector<io::NamedPlanePose> poses = io::centralPlanePoses(*mr);
    ASSERT_GE(poses.size(), 2u);
    const io::NamedPlanePose& P = poses[1];
    fusion::UltrasoundSimulation sim;
    sim.pose = P.pose;
    sim.sector = P.sector;
    sim.speckle.enabled = false;
    auto planeImages = std::make_shared<fusion::VolumeSequence>(fusion::simulatePlane(*mr, sim));

    fusion::Scene scene;
    fusion::VolumeLayer mrLayer;
    mrLayer.sequence = mr;
    mrLayer.visible = false;  // the plane alone is compared with the MR data
    scene.volumes.push_back(mrLayer);
    fusion::PlaneLayer plane;
    plane.images = planeImages;
    plane.opacity = 1.0;
    scene.planes.push_back(plane);
    const dvec3 centre = P.pose.pixelCentre(P.pose.size.x / 2, P.pose.size.y / 2);
    const double extent = std::max(P.pose.size.x * P.pose.pixelSizeMm.x, P.pose.size.y * P.pose.pixelSizeMm.y);
    scene.camera.target = centre;
    scene.camera.eye = centre + P.pose.normal() * (0.55 * extent / std::tan(glm::radians(30.0)));
    scene.camera.up = -P.pose.vAxis;

    render::GpuScene gpu;
    gpu.sync(scene);
    render::RayCaster caster;
    for (std::size_t k = 0; k < mr->frameCount(); ++k) {
        scene.planes[0].worldFromImage.clear();
        const double atPose = showAndCompare(scene, *mr, k, gpu, caster, sim);
        scene.planes[0].worldFromImage = {glm::translate(dmat4(1.0), P.pose.normal() * 5.0)};
        const double off = showAndCompare(scene, *mr, k, gpu, caster, sim);
        EXPECT_GE(atPose, 0.95) << "frame " << k;
        // Anatomy is smooth, so 5 mm off still correlates (about 0.93 here); "clearly lower" is
        // measured on what is left unexplained: at least ten times the mismatch at the pose.
        EXPECT_LT(off, atPose - 0.03) << "frame " << k << ": shown 5 mm off it still matches (" << off << " vs " << atPose << ")";
        EXPECT_GT(1.0 - off, 10.0 * (1.0 - atPose)) << "frame " << k;
        if (k == 0) std::printf("[ CORR     ] frame 0: at pose %.3f, 5 mm off %.3f\n", atPose, off);
    }
}
