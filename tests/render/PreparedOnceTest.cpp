// Prepare once, then draw: GpuScene::sync, which the viewer calls every frame, does its CPU work
// (march tables, brick classification, plane texels) when the scene changes and never at rest.
// Counted (GpuScene::preparedCounts, uploadCount), so that a change putting work back into the
// frame fails here, whatever the machine's speed.
#include "support/GlFixture.h"
#include "support/PhantomScene.h"

#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"

#include <chrono>
#include <cstdio>

using namespace phasecast;

class PreparedOnce : public test::GlTest {};

TEST_F(PreparedOnce, AFrameAtRestEvaluatesNothing) {
    fusion::Scene scene = test::fusedPhantomScene();  // two volumes, two planes
    render::GpuScene gpu;
    gpu.sync(scene);
    const render::GpuScene::PreparedCounts first = gpu.preparedCounts();
    EXPECT_EQ(first.marchTables, 2u) << "one table per volume layer, made once";
    EXPECT_EQ(first.brickClassifications, 2u) << "one classification per volume layer";
    const std::size_t uploads = gpu.uploadCount();

    // Playback at rest: the phase moves, nothing of the scene changes.
    constexpr int Frames = 200;
    const auto t0 = std::chrono::steady_clock::now();
    for (int n = 0; n < Frames; ++n) {
        scene.playback.phase = double(n % 40) / 40.0;
        gpu.sync(scene);
    }
    const double usPerSync = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / Frames;
    std::printf("[ AT REST  ] sync: %.1f us a frame (2 volumes, 2 planes)\n", usPerSync);
    EXPECT_EQ(gpu.preparedCounts().marchTables, first.marchTables);
    EXPECT_EQ(gpu.preparedCounts().brickClassifications, first.brickClassifications);
    EXPECT_EQ(gpu.uploadCount(), uploads);
}

TEST_F(PreparedOnce, AChangeIsPreparedOnceForTheLayerItTouches) {
    fusion::Scene scene = test::fusedPhantomScene();
    render::GpuScene gpu;
    gpu.sync(scene);
    const render::GpuScene::PreparedCounts first = gpu.preparedCounts();

    scene.volumes[1].opacity = 0.5;  // one layer's table, and its bricks, change
    for (int n = 0; n < 3; ++n) gpu.sync(scene);
    EXPECT_EQ(gpu.preparedCounts().marchTables, first.marchTables + 1);
    EXPECT_EQ(gpu.preparedCounts().brickClassifications, first.brickClassifications + 1);

    scene.render.stepScale *= 0.5;  // the step changes every layer's table
    for (int n = 0; n < 3; ++n) gpu.sync(scene);
    EXPECT_EQ(gpu.preparedCounts().marchTables, first.marchTables + 3);
    EXPECT_EQ(gpu.preparedCounts().brickClassifications, first.brickClassifications + 3);
}

TEST_F(PreparedOnce, APlaneFanChangedBelowAMillionthMakesNewTexels) {
    // The texels' key is the fan itself, compared exactly (it was once a string of the numbers
    // to six decimals, which kept stale texels for such a change).
    fusion::Scene scene = test::fusedPhantomScene();
    scene.planes[0].sector = fusion::SectorMode::Fan;
    scene.planes[0].fan.halfAngleDegrees = 30.0;
    render::GpuScene gpu;
    gpu.sync(scene);
    const std::size_t uploads = gpu.uploadCount();
    gpu.sync(scene);
    EXPECT_EQ(gpu.uploadCount(), uploads);
    scene.planes[0].fan.halfAngleDegrees += 1e-7;
    gpu.sync(scene);
    EXPECT_EQ(gpu.uploadCount(), uploads + scene.planes[0].images->frameCount()) << "the plane's frames, made again";
    gpu.sync(scene);
    EXPECT_EQ(gpu.uploadCount(), uploads + scene.planes[0].images->frameCount());
}
