// Empty-space skipping on real cardiac MR: every ACDC patient at the default transfer function
// (fusion::sceneForVolume, as `phasecast render` sets it up) keeps its picture within 50 dB of
// the unskipped march and never takes more samples. What it saves is printed: 1.02-1.23x on
// these stacks, not the 3x issue 9 asks for. The samples are where the picture is: rays along
// the 7-slice stack cross semi-opaque tissue in every 8 mm brick (also with bricks of 4 mm, or
// with everything below 45 % of the window transparent: at most 1.33x).
#include "support/GlFixture.h"
#include "support/ImageCompare.h"
#include "support/TestData.h"

#include "fusion/DefaultScene.h"
#include "fusion/SceneFrame.h"
#include "io/VolumeReader.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

using namespace phasecast;

namespace {
class AcdcSkipping : public test::GlTest {};
}  // namespace

TEST_F(AcdcSkipping, EveryPatientKeepsItsPictureAndNeverTakesMoreSamples) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    const ivec2 size{160, 160};
    int patients = 0;
    for (const auto& entry : std::filesystem::directory_iterator(test::dataDir() / "mr-4d-acdc")) {
        const std::string id = entry.path().filename().string();
        const auto nii = entry.path() / (id + "_4d.nii.gz");
        if (!std::filesystem::exists(nii)) continue;
        ++patients;
        fusion::Scene scene = fusion::sceneForVolume(std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(nii)));
        render::GpuScene gpu;
        gpu.sync(scene);
        render::RayCaster caster;
        const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
        scene.render.skipEmptySpace = false;
        const std::uint64_t full = caster.countSamples(scene, frame, gpu, size);
        const fusion::RgbaImage unskipped = caster.render(scene, frame, gpu, size);
        scene.render.skipEmptySpace = true;
        const std::uint64_t skipped = caster.countSamples(scene, frame, gpu, size);
        const fusion::RgbaImage picture = caster.render(scene, frame, gpu, size);
        const test::ImageDifference d = test::compareImages(picture, unskipped);
        std::printf("[ SAMPLES  ] %s: %llu unskipped, %llu skipped (%.2fx fewer), %.1f dB\n", id.c_str(),
                    (unsigned long long)full, (unsigned long long)skipped, double(full) / double(skipped), d.psnr);
        EXPECT_LE(skipped, full) << id;
        EXPECT_GE(d.psnr, 50.0) << id << " " << test::writeFailureImages("acdc-skip-" + id, picture, unskipped);
        EXPECT_GT(test::coveredFraction(picture), 0.05) << id << ": the heart must show";
    }
    EXPECT_GE(patients, 1);
}
