// The march fetches two lattice samples per loop iteration (PAIRED_STEPS) so that each ray's
// chains of dependent fetches overlap on a GPU; it must give the picture and the counted work
// of one sample an iteration exactly, in every configuration that changes the loop: empty-space
// skipping (the pair must not straddle an occupancy change), planes between the two samples,
// early termination after the first, temporal blending of two volumes, jitter, shading, and
// MIP (which does not pair). The work-group shape changes no pixel either.
#include "support/GlFixture.h"
#include "support/ImageCompare.h"
#include "support/PhantomScene.h"

#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

using namespace phasecast;

namespace {

class PairedSteps : public test::GlTest {};

const ivec2 Size{112, 96};

void expectSameMarch(const fusion::Scene& scene, double phase, const std::string& name) {
    render::GpuScene gpu;
    gpu.sync(scene);
    const fusion::SceneFrame frame = fusion::frameAt(scene, phase);
    render::RayCaster paired, single;
    single.setPairedSteps(false);
    const fusion::RgbaImage a = paired.render(scene, frame, gpu, Size), b = single.render(scene, frame, gpu, Size);
    EXPECT_GT(test::coveredFraction(b), 0.05) << name;
    EXPECT_EQ(a.pixels, b.pixels) << name << ": " << test::writeFailureImages("paired-" + name, a, b);
    const render::RayCaster::MarchCounts ca = paired.countMarch(scene, frame, gpu, Size), cb = single.countMarch(scene, frame, gpu, Size);
    EXPECT_GT(cb.samples, 1000u) << name;
    EXPECT_EQ(ca.samples, cb.samples) << name;
    EXPECT_EQ(ca.visibleSamples, cb.visibleSamples) << name;
    EXPECT_EQ(ca.brickVisits, cb.brickVisits) << name;
    EXPECT_EQ(ca.volumeFetches, cb.volumeFetches) << name;
    EXPECT_EQ(ca.volumesInside, cb.volumesInside) << name;
}

}  // namespace

TEST_F(PairedSteps, OneVolumeSkippedAndUnskipped) {
    fusion::Scene scene = test::phantomScene(64, 3, 1.5);
    expectSameMarch(scene, 0.0, "skipped");
    scene.render.skipEmptySpace = false;
    expectSameMarch(scene, 0.0, "unskipped");
}

TEST_F(PairedSteps, FusedBlendedWithPlanesJitterAndShading) {
    fusion::Scene scene = test::fusedPhantomScene();
    expectSameMarch(scene, 0.3, "fused");
    scene.render.jitter = true;
    scene.volumes[0].shading.enabled = true;
    expectSameMarch(scene, 0.3, "fused-jitter-shaded");
    scene.render.terminationOpacity = 0.6;  // rays end early, often after the first of a pair
    expectSameMarch(scene, 0.3, "fused-early-termination");
}

TEST_F(PairedSteps, MaximumIntensityProjection) {
    fusion::Scene scene = test::phantomScene(48, 1, 1.6);
    scene.render.mode = fusion::RenderMode::MaximumIntensity;
    expectSameMarch(scene, 0.0, "mip");
}

// The march's work-group shape (bench --tiles measures it) changes which invocations run
// together, never a pixel: an 8x8 and a 32x2 tiling, and one whose tiles overhang the picture.
TEST_F(PairedSteps, TheWorkGroupShapeChangesNoPixel) {
    const fusion::Scene scene = test::fusedPhantomScene();
    render::GpuScene gpu;
    gpu.sync(scene);
    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.3);
    render::RayCaster square, wide, odd;
    wide.setTile({32, 2});
    odd.setTile({5, 7});
    const fusion::RgbaImage a = square.render(scene, frame, gpu, Size);
    EXPECT_EQ(wide.render(scene, frame, gpu, Size).pixels, a.pixels);
    EXPECT_EQ(odd.render(scene, frame, gpu, Size).pixels, a.pixels);
}
