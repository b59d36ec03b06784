// Sequences over the GPU memory budget stream through a ring of frame textures. With a budget
// of 3 frames of a 20-frame sequence, playback shows the same pictures, phase for phase, as
// resident playback once the ring has caught up; while a frame is still on its way the nearest
// resident one is drawn, and the GPU scene says which (never a wrong phase silently).
#include "support/GlFixture.h"
#include "support/ImageCompare.h"
#include "support/SyntheticVolumes.h"

#include "fusion/DefaultScene.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

using namespace phasecast;

namespace {

constexpr int Phases = 20;
const ivec2 Size{64, 64};

fusion::Scene beatingSphere() {
    fusion::VolumeGeometry g;
    g.dims = {40, 36, 32};
    g.spacing = {2.0, 2.0, 2.5};
    g.origin = -dvec3(g.dims - 1) * g.spacing * 0.5;
    auto seq = test::sampleOnGrid(g, Phases, [](const dvec3& p, double phi) {
        const dvec3 centre(20.0 * std::cos(6.2832 * phi), 15.0 * std::sin(6.2832 * phi), 0.0);
        return glm::length(p - centre) < 10.0 ? 0.9 : 0.05;
    });
    fusion::Scene scene = fusion::sceneForVolume(seq);
    scene.volumes[0].transferFunction = fusion::TransferFunction::grayscaleRamp(0.0, 40000.0);
    return scene;
}

class Streaming : public test::GlTest {};

TEST_F(Streaming, ThreeFrameBudgetPlaysTheSamePicturesAsResident) {
    const fusion::Scene scene = beatingSphere();
    const std::size_t frameBytes = scene.volumes[0].sequence->bytesPerFrame();
    render::GpuScene resident;
    resident.sync(scene);
    render::GpuScene streamed(3 * frameBytes + 64 * 1024);  // frames + the small textures beside
    streamed.sync(scene);
    ASSERT_FALSE(resident.streamed(scene.volumes[0]));
    ASSERT_TRUE(streamed.streamed(scene.volumes[0]));
    EXPECT_LE(streamed.gpuBytes(), 3 * frameBytes + 64 * 1024) << "the ring stays within its budget";
    const std::size_t firstFill = streamed.uploadCount();
    // The first fill: all slots but one (a ring keeps a slot drawable while uploads are in flight).
    EXPECT_EQ(firstFill, 2u);

    render::RayCaster caster;
    for (int direction : {1, -1})
        for (int i = 0; i < 2 * Phases; ++i) {
            const int k = ((direction * i) % Phases + Phases) % Phases;
            const fusion::SceneFrame frame = fusion::frameAt(scene, double(k) / Phases);
            streamed.prefetch(scene, frame, direction);
            streamed.finishStreaming();
            const render::FrameView view = streamed.volumeFrame(scene.volumes[0], frame.volumes[0].frames.a);
            ASSERT_FALSE(view.substituted()) << "frame " << k << " was requested and waited for";
            const fusion::RgbaImage expected = caster.render(scene, frame, resident, Size);
            const fusion::RgbaImage actual = caster.render(scene, frame, streamed, Size);
            const test::ImageDifference d = test::compareImages(actual, expected);
            ASSERT_EQ(d.maxDifference, 0) << "phase " << k << " direction " << direction;
        }
    // Three slots for more frames than that: playing them streams, and the count says so.
    EXPECT_GT(streamed.uploadCount(), firstFill + std::size_t(Phases)) << "streamed frames count as uploads";
    EXPECT_EQ(resident.uploadCount(), std::size_t(Phases)) << "resident playback uploads nothing";
}

TEST_F(Streaming, AFrameNotYetResidentShowsTheNearestAndSaysSo) {
    const fusion::Scene scene = beatingSphere();
    const std::size_t frameBytes = scene.volumes[0].sequence->bytesPerFrame();
    render::GpuScene resident;
    resident.sync(scene);
    render::GpuScene streamed(3 * frameBytes + 64 * 1024);
    streamed.sync(scene);
    render::RayCaster caster;
    std::size_t substituted = 0;
    // Jump around without waiting: what is drawn is always the frame the scene reports.
    for (int k : {10, 11, 12, 3, 4, 17, 18, 19, 0}) {
        const fusion::SceneFrame frame = fusion::frameAt(scene, double(k) / Phases);
        streamed.prefetch(scene, frame, 1);
        const render::FrameView view = streamed.volumeFrame(scene.volumes[0], frame.volumes[0].frames.a);
        if (view.substituted()) ++substituted;
        const fusion::SceneFrame shown = fusion::frameAt(scene, double(view.frame) / Phases);
        const test::ImageDifference d =
            test::compareImages(caster.render(scene, frame, streamed, Size), caster.render(scene, shown, resident, Size));
        EXPECT_EQ(d.maxDifference, 0) << "asked for " << k << ", drew frame " << view.frame;
    }
    std::printf("[ STREAM   ] %zu of 9 jumps drew the nearest resident frame\n", substituted);
}

// A sequence over the budget whose frames are still being read (a progressive open): phase 0 is
// drawn as soon as frame 0 is in, every other phase from the nearest frame in until its own
// comes, and once all are in playback streams the same pictures as resident.
TEST_F(Streaming, AnArrivingSequenceOverTheBudgetShowsFrameZeroAtOnce) {
    const fusion::Scene whole = beatingSphere();
    const fusion::VolumeSequence& all = *whole.volumes[0].sequence;
    auto arriving = std::make_shared<fusion::VolumeSequence>(all);
    for (std::size_t k = 1; k < arriving->frames.size(); ++k) arriving->frames[k].reset();
    fusion::Scene scene = whole;
    scene.volumes[0].sequence = arriving;
    const std::size_t frameBytes = all.bytesPerFrame();
    render::GpuScene resident;
    resident.sync(whole);
    render::GpuScene streamed(3 * frameBytes + 64 * 1024);
    ASSERT_FALSE(streamed.fitsResident(*arriving));
    streamed.sync(scene);
    ASSERT_TRUE(streamed.streamed(scene.volumes[0]));
    EXPECT_FALSE(streamed.volumesComplete(scene));
    render::RayCaster caster;
    const fusion::SceneFrame phase0 = fusion::frameAt(scene, 0.0);
    EXPECT_EQ(test::compareImages(caster.render(scene, phase0, streamed, Size), caster.render(whole, phase0, resident, Size)).maxDifference, 0);
    // Frame 7 is not read yet: the ring cannot have it, and frame 0 stands in.
    const fusion::SceneFrame phase7 = fusion::frameAt(scene, 7.0 / Phases);
    streamed.prefetch(scene, phase7, 1);
    streamed.finishStreaming();
    const render::FrameView view = streamed.volumeFrame(scene.volumes[0], 7);
    EXPECT_TRUE(view.substituted());
    EXPECT_EQ(view.frame, 0u);

    for (std::size_t k = 1; k < arriving->frames.size(); ++k) {
        arriving->frames[k] = all.frames[k];
        streamed.sync(scene);
    }
    EXPECT_TRUE(streamed.volumesComplete(scene));
    for (int k = 0; k < Phases; ++k) {
        const fusion::SceneFrame frame = fusion::frameAt(scene, double(k) / Phases);
        streamed.prefetch(scene, frame, 1);
        streamed.finishStreaming();
        ASSERT_FALSE(streamed.volumeFrame(scene.volumes[0], frame.volumes[0].frames.a).substituted()) << "frame " << k;
        const test::ImageDifference d =
            test::compareImages(caster.render(scene, frame, streamed, Size), caster.render(whole, frame, resident, Size));
        ASSERT_EQ(d.maxDifference, 0) << "phase " << k;
    }
    EXPECT_LE(streamed.gpuBytes(), 3 * frameBytes + 64 * 1024) << "the ring stays within its budget";
}

}  // namespace
