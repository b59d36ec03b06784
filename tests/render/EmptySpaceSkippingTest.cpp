// Empty-space skipping: the march leaps over bricks that classify as transparent. Work is
// measured as counted samples (the COUNT_SAMPLES variant), a deterministic number on llvmpipe
// and on a GPU. The unskipped march must take exactly the CPU reference's samples; skipping
// must cut them (>= 2x on the phantom at its default transfer function) while the picture
// stays within 50 dB of the unskipped one and within the usual bound of the reference.
#include "support/GlFixture.h"
#include "support/PhantomScene.h"
#include "support/ImageCompare.h"
#include "support/SkipComparison.h"

#include "fusion/BrickGrid.h"
#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"
#include "fusion/PhantomUltrasound.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"
#include "render/reference/CpuRayCaster.h"

#include <algorithm>

using namespace phasecast;

namespace {

const ivec2 Size{128, 128};

fusion::Scene phantomScene() { return test::phantomScene(64, 3, 1.5); }

class EmptySpaceSkipping : public test::GlTest {};

TEST_F(EmptySpaceSkipping, UnskippedMarchTakesTheReferenceSamples) {
    fusion::Scene scene = phantomScene();
    const test::ReferenceSamples counts = test::unskippedAndReferenceSamples(scene, fusion::frameAt(scene, 0.0), Size);
    const std::uint64_t gpuSamples = counts.march, referenceSamples = counts.reference;
    EXPECT_GT(referenceSamples, 100000u);
    // The same ray lattice and termination; a float-vs-double difference in where a ray's
    // accumulated opacity crosses 0.99 may end a few rays one sample apart.
    EXPECT_NEAR(double(gpuSamples), double(referenceSamples), 1e-4 * double(referenceSamples));
}

TEST_F(EmptySpaceSkipping, SkippingCutsSamplesAndKeepsThePicture) {
    fusion::Scene scene = phantomScene();
    render::GpuScene gpu;
    gpu.sync(scene);
    render::RayCaster caster;
    for (double phase : {0.0, fusion::PhantomEndSystole}) {
        const fusion::SceneFrame frame = fusion::frameAt(scene, phase);
        const test::SkipComparison c = test::marchWithAndWithoutSkipping(scene, frame, gpu, caster, Size);
        const render::RayCaster::MarchCounts &fullCounts = c.full, &skippedCounts = c.skipped;
        const fusion::RgbaImage &unskipped = c.unskipped, &picture = c.picture;
        const std::uint64_t full = fullCounts.samples, skipped = skippedCounts.samples;
        // Only transparent samples may be skipped: the visible ones stay, ray for ray.
        EXPECT_EQ(skippedCounts.visibleSamples, fullCounts.visibleSamples);
        EXPECT_GT(fullCounts.visibleSamples, 0u);
        EXPECT_GT(skippedCounts.brickVisits, 0u);
        EXPECT_EQ(fullCounts.brickVisits, 0u) << "the unskipped march looks up no brick";
        const fusion::RgbaImage reference = render::reference::renderReference(scene, frame, Size);
        std::printf("[ SAMPLES  ] phase %.2f: %llu unskipped, %llu skipped (%.2fx fewer; %llu visible), %llu brick visits\n",
                    phase, (unsigned long long)full, (unsigned long long)skipped, double(full) / double(skipped),
                    (unsigned long long)fullCounts.visibleSamples, (unsigned long long)skippedCounts.brickVisits);
        EXPECT_GE(double(full), 2.0 * double(skipped)) << "skipping should at least halve the samples";
        const test::ImageDifference vsFull = test::compareImages(picture, unskipped);
        const test::ImageDifference vsReference = test::compareImages(picture, reference);
        std::printf("[ PSNR     ] skipped vs unskipped %.1f dB, vs reference %.1f dB\n", vsFull.psnr, vsReference.psnr);
        EXPECT_GE(vsFull.psnr, 50.0) << test::writeFailureImages("skip-vs-full", picture, unskipped);
        EXPECT_GE(vsReference.psnr, 40.0) << test::writeFailureImages("skip-vs-reference", picture, reference);
        EXPECT_GT(test::coveredFraction(picture), 0.05) << "the phantom must show";
    }
}

TEST_F(EmptySpaceSkipping, OccupancyFollowsTheTransferFunction) {
    fusion::Scene scene = phantomScene();
    render::GpuScene gpu;
    gpu.sync(scene);
    render::RayCaster caster;
    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
    const std::uint64_t before = caster.countSamples(scene, frame, gpu, Size);
    const std::size_t uploads = gpu.uploadCount();
    // Every value visible: nothing can be skipped, and the march takes the full samples.
    fusion::TransferFunction& tf = scene.volumes[0].transferFunction;
    for (auto& p : tf.points) p.rgba.a = std::max(p.rgba.a, 0.01);
    gpu.sync(scene);
    scene.render.skipEmptySpace = false;
    const std::uint64_t full = caster.countSamples(scene, frame, gpu, Size);
    scene.render.skipEmptySpace = true;
    const std::uint64_t after = caster.countSamples(scene, frame, gpu, Size);
    EXPECT_EQ(after, full) << "an everywhere-opaque transfer function leaves no brick to skip";
    EXPECT_GT(after, before);
    EXPECT_EQ(gpu.uploadCount(), uploads) << "a transfer-function change re-uploads no frame";
}

// A fused scene (MR and a 3D ultrasound over it): each step samples only the volumes whose
// brick there is occupied. A volume whose brick is transparent would add nothing, so the picture
// is the unskipped one, and the fetches per step fall below what sampling every volume inside
// its box takes.
TEST_F(EmptySpaceSkipping, FusedStepsFetchOnlyOccupiedVolumes) {
    fusion::Scene scene = phantomScene();
    fusion::PhantomVolumeOptions us;
    us.size = 32;
    us.spacingMm = 3.0;
    scene.volumes.push_back(fusion::phantomUltrasoundLayer(fusion::simulatePhantomVolume(us), us.spacingMm));
    render::GpuScene gpu;
    gpu.sync(scene);
    render::RayCaster caster;
    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
    const test::SkipComparison c = test::marchWithAndWithoutSkipping(scene, frame, gpu, caster, Size);
    const render::RayCaster::MarchCounts &full = c.full, &skipped = c.skipped;
    const fusion::RgbaImage &unskipped = c.unskipped, &picture = c.picture;
    std::printf("[ FETCHES  ] unskipped %llu steps, %llu fetches; skipped %llu steps inside %llu volumes, %llu fetched\n",
                (unsigned long long)full.samples, (unsigned long long)full.volumeFetches,
                (unsigned long long)skipped.samples, (unsigned long long)skipped.volumesInside,
                (unsigned long long)skipped.volumeFetches);
    EXPECT_EQ(skipped.visibleSamples, full.visibleSamples);
    EXPECT_EQ(full.volumeFetches, full.volumesInside) << "without skipping every volume a step is inside is sampled";
    EXPECT_GT(full.volumeFetches, full.samples + full.samples / 10) << "the two volumes overlap along many steps";
    EXPECT_GE(skipped.volumeFetches, skipped.visibleSamples);
    EXPECT_LT(double(skipped.volumeFetches), 0.8 * double(skipped.volumesInside))
        << "where one volume's brick is transparent only the other is fetched";
    const test::ImageDifference vsFull = test::compareImages(picture, unskipped);
    std::printf("[ PSNR     ] skipped vs unskipped %.1f dB\n", vsFull.psnr);
    EXPECT_GE(vsFull.psnr, 50.0) << test::writeFailureImages("fused-skip-vs-full", picture, unskipped);
    EXPECT_GT(test::coveredFraction(picture), 0.05);
}

std::vector<std::uint8_t> textureBytes(const render::gl::Texture& t) {
    std::vector<std::uint8_t> bytes(std::size_t(t.width()) * t.height() * t.depth());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(t.id(), 0, GL_RED, GL_UNSIGNED_BYTE, GLsizei(bytes.size()), bytes.data());
    return bytes;
}

// A sequence whose frames arrive one by one (out of order, a transfer-function change between
// two of them) ends with the occupancy and the occupied boxes of the same sequence made resident
// at once: each arriving frame's part is classified and uploaded alone.
TEST_F(EmptySpaceSkipping, AnArrivingSequenceEndsWithTheResidentOccupancy) {
    const fusion::Scene whole = phantomScene();
    const fusion::VolumeSequence& all = *whole.volumes[0].sequence;
    auto arriving = std::make_shared<fusion::VolumeSequence>(all);
    for (auto& f : arriving->frames) f.reset();
    fusion::Scene scene = whole;
    scene.volumes[0].sequence = arriving;
    render::GpuScene gpu;
    const std::size_t order[] = {2, 0, 1};
    for (std::size_t i = 0; i < 3; ++i) {
        const std::size_t k = order[i];
        arriving->frames[k] = all.frames[k];
        if (i == 1) {  // a transfer-function change while frames still arrive: rebuilt whole
            for (auto& p : scene.volumes[0].transferFunction.points) p.rgba.a *= 0.5;
        }
        gpu.sync(scene);
        // A frame not in yet counts as all occupied.
        for (std::size_t f = 0; f < 3; ++f) {
            const bool in = std::find(order, order + i + 1, f) != order + i + 1;
            if (in) continue;
            const auto [lo, hi] = gpu.occupiedBox(0, f);
            EXPECT_EQ(lo, glm::vec3(0.0f) - 1e-3f / glm::vec3(all.geometry.dims)) << "frame " << f;
            EXPECT_EQ(hi, glm::vec3(1.0f) + 1e-3f / glm::vec3(all.geometry.dims)) << "frame " << f;
        }
    }
    fusion::Scene resident = whole;
    resident.volumes[0].transferFunction = scene.volumes[0].transferFunction;
    render::GpuScene residentGpu;
    residentGpu.sync(resident);
    ASSERT_TRUE(gpu.volumesComplete(scene));
    EXPECT_EQ(gpu.bricks(0), residentGpu.bricks(0));
    const std::vector<std::uint8_t> got = textureBytes(gpu.occupancy(0)), expected = textureBytes(residentGpu.occupancy(0));
    EXPECT_EQ(got, expected);
    EXPECT_GT(std::count(expected.begin(), expected.end(), 0), 0) << "some bricks are empty, so equality means something";
    for (std::size_t f = 0; f < 3; ++f) {
        EXPECT_EQ(gpu.occupiedBox(0, f).first, residentGpu.occupiedBox(0, f).first) << "frame " << f;
        EXPECT_EQ(gpu.occupiedBox(0, f).second, residentGpu.occupiedBox(0, f).second) << "frame " << f;
    }
}

}  // namespace
