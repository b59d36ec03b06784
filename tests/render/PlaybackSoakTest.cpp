// A long run of the beating playback path (issue 10): 10,000 frames of the phase clock driving
// GpuScene::sync and RayCaster::render at a small size. After a warm-up (shader variants built,
// driver pools filled) it must show no GL error, no upload, flat GPU memory accounting, host
// memory growth of at most 5 MB (resident and live heap; the live heap alone under ASan, whose
// quarantine of freed blocks fills the resident size by design), and the same picture for the
// same phase at the end as at the start (a leak or a stale binding that blacked the picture out
// would not pass).
#include "support/GlFixture.h"
#include "support/HostMemory.h"
#include "support/ImageCompare.h"
#include "support/SyntheticVolumes.h"

#include "fusion/DefaultScene.h"
#include "fusion/PhaseClock.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

#include <string>

using namespace phasecast;

namespace {

constexpr int Phases = 8;
constexpr int Frames = 10000;
constexpr int WarmUp = 200;

std::size_t coveredPixels(const fusion::RgbaImage& image) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4)
        n += image.pixels[i] + image.pixels[i + 1] + image.pixels[i + 2] > 30 ? 1 : 0;
    return n;
}

}  // namespace

class PlaybackSoak : public test::GlTest {};

TEST_F(PlaybackSoak, TenThousandBeatingFramesLeakNothing) {
    fusion::VolumeGeometry g;
    g.dims = {24, 24, 20};
    g.spacing = {3.0, 3.0, 3.5};
    g.origin = -dvec3(g.dims - 1) * g.spacing * 0.5;
    // A ball that moves with the phase: every phase is a different picture.
    auto seq = test::sampleOnGrid(g, Phases, [](const dvec3& p, double phi) {
        return glm::length(p - dvec3(-20.0 + 40.0 * phi, 0.0, 0.0)) < 12.0 ? 0.9 : 0.0;
    });
    fusion::Scene scene = fusion::sceneForVolume(seq);
    scene.volumes[0].transferFunction = fusion::TransferFunction::grayscaleRamp(0.0, 40000.0);

    render::GpuScene gpu;
    gpu.sync(scene);
    render::RayCaster caster;
    // 60 bpm and frames 1/8 s apart: the clock steps through the phases exactly (0.125 is a
    // binary fraction), so frame n shows phase n mod 8.
    fusion::PhaseClock clock(60.0);
    clock.play();
    const ivec2 size{32, 32};
    std::vector<fusion::RgbaImage> firstBeat;
    std::size_t rssAfterWarmUp = 0, heapAfterWarmUp = 0, gpuBytesAfterWarmUp = 0, uploadsAfterWarmUp = 0;
    int glErrors = 0;
    GLenum firstError = GL_NO_ERROR;
    for (int n = 0; n < Frames; ++n) {
        gpu.sync(scene);  // as the viewer, every frame
        const fusion::SceneFrame frame = fusion::frameAt(scene, clock.phase());
        ASSERT_EQ(frame.volumes[0].frames.a, std::size_t(n % Phases)) << "frame " << n;
        const fusion::RgbaImage image = caster.render(scene, frame, gpu, size);
        for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
            if (n >= WarmUp && glErrors++ == 0) firstError = e;
        if (n < Phases) firstBeat.push_back(image);
        if (n == WarmUp) {
            rssAfterWarmUp = test::residentBytes();
            heapAfterWarmUp = test::liveHeapBytes();
            gpuBytesAfterWarmUp = gpu.gpuBytes();
            uploadsAfterWarmUp = gpu.uploadCount();
        }
        if (n >= Frames - Phases) {
            const auto d = test::compareImages(image, firstBeat[std::size_t(n % Phases)]);
            EXPECT_EQ(d.maxDifference, 0) << "frame " << n << " differs from the same phase in the first beat";
            EXPECT_GT(coveredPixels(image), 20u) << "frame " << n << " shows the ball";
        }
        clock.advance(1.0 / Phases);
    }
    EXPECT_EQ(glErrors, 0) << "first GL error after warm-up: 0x" << std::hex << firstError;
    EXPECT_EQ(gpu.uploadCount(), uploadsAfterWarmUp) << "playback uploads nothing";
    EXPECT_EQ(gpu.gpuBytes(), gpuBytesAfterWarmUp) << "GPU memory accounting stays flat";
    const double heapGrowthMb = (double(test::liveHeapBytes()) - double(heapAfterWarmUp)) / 1e6;
    EXPECT_LE(heapGrowthMb, 5.0) << "the live heap grew by " << heapGrowthMb << " MB over " << Frames - WarmUp << " frames";
    if (!test::AddressSanitized) {
        const double growthMb = (double(test::residentBytes()) - double(rssAfterWarmUp)) / 1e6;
        EXPECT_LE(growthMb, 5.0) << "resident memory grew by " << growthMb << " MB over " << Frames - WarmUp << " frames";
    }
}
