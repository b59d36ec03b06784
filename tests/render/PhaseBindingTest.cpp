// Resident phases: every phase is uploaded once; beating playback only rebinds. With each
// phase marked differently (a ball at a phase-dependent place), the picture at phase k must
// match the reference of phase k, and not that of its neighbours, for every k in playback order.
#include "support/GlFixture.h"
#include "support/ImageCompare.h"
#include "support/SyntheticVolumes.h"

#include "fusion/DefaultScene.h"
#include "fusion/PhaseClock.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"
#include "render/reference/CpuRayCaster.h"

#include <set>

using namespace phasecast;

namespace {
constexpr int Phases = 8;
dvec3 markerAt(double phi) { return dvec3(-40.0 + 80.0 * phi, 0.0, 20.0 * std::sin(6.283 * phi)); }
}  // namespace

class PhaseBinding : public test::GlTest {};

// Bytes of a sequence's brick-occupancy texture: one byte per brick per frame, bricks between
// voxel centres (dims - 1 intervals along an axis, brickShape of them a brick).
std::size_t occupancyBytes(const fusion::VolumeGeometry& g, std::size_t frames) {
    const ivec3 shape = fusion::BrickGrid::brickShape(g);
    const ivec3 b = glm::max((g.dims - 1 + shape - 1) / shape, ivec3(1));
    return std::size_t(b.x) * b.y * b.z * frames;
}

TEST_F(PhaseBinding, BeatingPlaybackShowsEachPhaseWithoutUploading) {
    fusion::VolumeGeometry g;
    g.dims = {48, 40, 36};
    g.spacing = {2.5, 2.5, 3.0};
    g.origin = -dvec3(g.dims - 1) * g.spacing * 0.5;
    auto seq = test::sampleOnGrid(g, Phases, [](const dvec3& p, double phi) {
        return glm::length(p - markerAt(phi)) < 9.0 ? 0.9 : 0.0;
    });
    fusion::Scene scene = fusion::sceneForVolume(seq);
    scene.volumes[0].transferFunction = fusion::TransferFunction::grayscaleRamp(0.0, 40000.0);

    std::vector<fusion::RgbaImage> references;
    for (int k = 0; k < Phases; ++k)
        references.push_back(render::reference::renderReference(scene, fusion::frameAt(scene, double(k) / Phases), {96, 96}));

    render::GpuScene gpu;
    gpu.sync(scene);
    const std::size_t uploads = gpu.uploadCount();
    EXPECT_EQ(uploads, std::size_t(Phases));
    // Frames, RGBA16F transfer rows, and one R8 occupancy texel per 8^3 brick per frame.
    EXPECT_EQ(gpu.gpuBytes(), std::size_t(Phases) * g.voxelCount() * 2 + 256 * 4 * 8 + occupancyBytes(g, Phases));

    // Drive the clock as the viewer does: 60 bpm, frames at 1/Phases s, two beats.
    fusion::PhaseClock clock(60.0);
    clock.play();
    render::RayCaster caster;
    for (int n = 0; n < 2 * Phases; ++n) {
        const int expected = n % Phases;
        const fusion::SceneFrame frame = fusion::frameAt(scene, clock.phase());
        ASSERT_EQ(frame.volumes[0].frames.a, std::size_t(expected)) << "clock phase " << clock.phase();
        gpu.sync(scene);  // what the viewer calls every frame: must upload nothing
        const fusion::RgbaImage image = caster.render(scene, frame, gpu, {96, 96});
        const auto same = test::compareImages(image, references[expected]);
        const auto next = test::compareImages(image, references[(expected + 1) % Phases]);
        EXPECT_GE(same.psnr, 40.0) << "phase " << expected;
        EXPECT_LT(next.psnr, 30.0) << "phase " << expected << " looks like its successor";
        clock.advance(1.0 / Phases);
    }
    EXPECT_EQ(gpu.uploadCount(), uploads) << "playback re-uploaded textures";
}

TEST_F(PhaseBinding, OneClockDrivesEveryModalityThroughSeveralCycles) {
    // 20 MR phases, a 13-frame 3D ultrasound and a 43-frame echo plane stay in step: at every
    // clock tick each modality shows the frame nearest to the clock's phase, and switching
    // frames binds resident textures without a single upload.
    fusion::VolumeGeometry g;
    g.dims = {16, 16, 16};
    g.spacing = {4.0, 4.0, 4.0};
    g.origin = -dvec3(30.0);
    const auto blob = [](const dvec3& p, double phi) { return glm::length(p - markerAt(phi)) < 12.0 ? 0.8 : 0.05; };
    fusion::Scene scene = fusion::sceneForVolume(test::sampleOnGrid(g, 20, blob));
    fusion::VolumeLayer us;
    us.sequence = test::sampleOnGrid(g, 13, blob);
    us.transferFunction = fusion::TransferFunction::ultrasound(0.0, 40000.0);
    scene.volumes.push_back(us);
    fusion::PlaneLayer echo;
    echo.images = test::makePlane(dvec3(0.0), dvec3(1, 0, 0), dvec3(0, 0, -1), 80.0, 32, 43);
    scene.planes.push_back(echo);

    render::GpuScene gpu;
    gpu.sync(scene);
    const std::size_t uploads = gpu.uploadCount();
    EXPECT_EQ(uploads, 20u + 13u + 43u);
    render::RayCaster caster;
    fusion::PhaseClock clock(72.0);  // 0.833 s per beat
    clock.play();
    const double dt = 1.0 / 60.0;
    std::set<std::size_t> seenEcho;
    int ticks = 0;
    while (clock.cycle() < 3) {
        const double phi = clock.phase();
        const fusion::SceneFrame frame = fusion::frameAt(scene, phi);
        // Nearest frame; exactly half-way between two frames goes to the earlier one.
        const auto expected = [&](std::size_t n) { return std::size_t(std::floor(phi * double(n) + 0.5 - 1e-9)) % n; };
        ASSERT_EQ(frame.volumes.size(), 2u);
        ASSERT_EQ(frame.planes.size(), 1u);
        EXPECT_EQ(frame.volumes[0].frames.a, expected(20)) << "MR at phase " << phi;
        EXPECT_EQ(frame.volumes[1].frames.a, expected(13)) << "3D US at phase " << phi;
        EXPECT_EQ(frame.planes[0].frames.a, expected(43)) << "echo at phase " << phi;
        seenEcho.insert(frame.planes[0].frames.a);
        gpu.sync(scene);
        caster.render(scene, frame, gpu, {24, 24});
        clock.advance(dt);
        ++ticks;
    }
    EXPECT_GT(ticks, 140);
    EXPECT_GE(seenEcho.size(), 40u) << "playback at 60 Hz should show nearly every echo frame";
    EXPECT_EQ(gpu.uploadCount(), uploads) << "switching frames re-uploaded textures";
    EXPECT_EQ(gpu.gpuBytes(), (20u + 13u) * g.voxelCount() * 2 + 43u * 32 * 32 * 4 + 256u * 4 * 8 +
                                  occupancyBytes(g, 20) + occupancyBytes(g, 13));
}
