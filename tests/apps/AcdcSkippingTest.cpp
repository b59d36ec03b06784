// Empty-space skipping on real cardiac MR: every ACDC patient at the default transfer function
// (fusion::sceneForVolume, as `phasecast render` sets it up) keeps its picture within 50 dB of
// the unskipped march, never takes more samples, and keeps every sample with non-zero opacity
// (the skipped bricks were transparent). On the largest patient the unskipped march takes the
// CPU reference's samples. What skipping saves is printed with its ceiling: at this transfer
// function about half of the unskipped march's samples are visible (body tissue fills the
// cropped field of view), so no lossless skipping can save more than 1.5-2.0x on these stacks;
// the 8 mm bricks save 1.05-1.30x (docs/PERFORMANCE.md).
#include "support/GlFixture.h"
#include "support/ImageCompare.h"
#include "support/SkipComparison.h"
#include "support/TestData.h"

#include "fusion/DefaultScene.h"
#include "fusion/SceneFrame.h"
#include "io/VolumeReader.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

#include <algorithm>

using namespace phasecast;

namespace {

class AcdcSkipping : public test::GlTest {};

const ivec2 Size{160, 160};

std::vector<std::filesystem::path> acdcFiles() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(test::dataDir() / "mr-4d-acdc")) {
        const std::string id = entry.path().filename().string();
        const auto nii = entry.path() / (id + "_4d.nii.gz");
        if (std::filesystem::exists(nii)) files.push_back(nii);
    }
    std::sort(files.begin(), files.end());
    return files;
}

fusion::Scene acdcScene(const std::filesystem::path& nii) {
    return fusion::sceneForVolume(std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(nii)));
}

}  // namespace

TEST_F(AcdcSkipping, EveryPatientKeepsItsPictureAndEveryVisibleSample) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    int patients = 0;
    for (const auto& nii : acdcFiles()) {
        const std::string id = nii.parent_path().filename().string();
        ++patients;
        fusion::Scene scene = acdcScene(nii);
        render::GpuScene gpu;
        gpu.sync(scene);
        render::RayCaster caster;
        const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
        const test::SkipComparison c = test::marchWithAndWithoutSkipping(scene, frame, gpu, caster, Size);
        const render::RayCaster::MarchCounts &full = c.full, &skipped = c.skipped;
        const fusion::RgbaImage &unskipped = c.unskipped, &picture = c.picture;
        const test::ImageDifference d = test::compareImages(picture, unskipped);
        std::printf("[ SAMPLES  ] %s: %llu unskipped, %llu skipped (%.2fx fewer; %llu visible: at most %.2fx), "
                    "%llu brick visits, %.1f dB\n",
                    id.c_str(), (unsigned long long)full.samples, (unsigned long long)skipped.samples,
                    double(full.samples) / double(skipped.samples), (unsigned long long)full.visibleSamples,
                    double(full.samples) / double(full.visibleSamples), (unsigned long long)skipped.brickVisits, d.psnr);
        EXPECT_LE(skipped.samples, full.samples) << id;
        // Only transparent samples may be skipped: the visible ones, and hence the termination
        // of every ray, stay the same.
        EXPECT_EQ(skipped.visibleSamples, full.visibleSamples) << id;
        EXPECT_GE(d.psnr, 50.0) << id << " " << test::writeFailureImages("acdc-skip-" + id, picture, unskipped);
        EXPECT_GT(test::coveredFraction(picture), 0.05) << id << ": the heart must show";
    }
    EXPECT_GE(patients, 1);
}

TEST_F(AcdcSkipping, UnskippedMarchTakesTheReferenceSamplesOnTheLargestPatient) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    const auto files = acdcFiles();
    if (files.empty()) GTEST_SKIP() << "no ACDC patient in " << test::dataDir() / "mr-4d-acdc";
    // The largest: most voxels over all frames.
    std::filesystem::path largest;
    std::size_t most = 0;
    for (const auto& nii : files) {
        const fusion::VolumeSequence s = io::readVolumeSequence(nii);
        if (s.geometry.voxelCount() * s.frameCount() > most) {
            most = s.geometry.voxelCount() * s.frameCount();
            largest = nii;
        }
    }
    fusion::Scene scene = acdcScene(largest);
    const test::ReferenceSamples counts = test::unskippedAndReferenceSamples(scene, fusion::frameAt(scene, 0.0), Size);
    const std::uint64_t gpuSamples = counts.march, referenceSamples = counts.reference;
    std::printf("[ SAMPLES  ] %s: march %llu, reference %llu\n", largest.filename().c_str(),
                (unsigned long long)gpuSamples, (unsigned long long)referenceSamples);
    EXPECT_GT(referenceSamples, 100000u);
    // As on the phantom (EmptySpaceSkippingTest): float-vs-double termination may end a few
    // rays one sample apart.
    EXPECT_NEAR(double(gpuSamples), double(referenceSamples), 1e-4 * double(referenceSamples));
}
