// The readers on the real data in ../shared/data (skipped when absent): ACDC cines, the
// oblique RESECT ultrasound volume, PLUS reconstructed volumes.
#include "io/Describe.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <cmath>

using namespace phasecast;
using namespace phasecast::test;

TEST(RealData, AcdcCinesHave16To35FramesAndTheirInfo) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dataDir() / "mr-4d-acdc")) {
        if (!entry.is_directory()) continue;
        const auto nii = entry.path() / (entry.path().filename().string() + "_4d.nii.gz");
        if (!std::filesystem::exists(nii)) continue;
        SCOPED_TRACE(nii.string());
        const auto s = io::readVolumeSequence(nii);
        EXPECT_GE(s.frameCount(), 16u);
        EXPECT_LE(s.frameCount(), 35u);
        EXPECT_EQ(s.phaseSource, fusion::PhaseSource::AcdcInfo);
        EXPECT_GE(s.endDiastoleFrame, 0);
        EXPECT_GT(s.endSystoleFrame, s.endDiastoleFrame);
        EXPECT_NEAR(s.geometry.spacing.z, 10.0, 0.5);
        ++files;
    }
    EXPECT_EQ(files, 8);
}

TEST(RealData, ResectUltrasoundIsOblique) {
    PHASECAST_REQUIRE_DATA("us-3d-resect/Case3-US.nii.gz");
    const auto j = io::describe(dataDir() / "us-3d-resect/Case3-US.nii.gz");
    EXPECT_EQ(j["dims"], nlohmann::json({256, 256, 288}));
    EXPECT_EQ(j["scalarType"], "float32");
    // Oblique: some axis is not along a world axis (an off-diagonal cosine well away from 0 and 1).
    double largestOffAxis = 0.0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const double a = std::abs(j["direction"][r][c].get<double>());
            largestOffAxis = std::max(largestOffAxis, std::min(a, 1.0 - a));
        }
    EXPECT_GT(largestOffAxis, 0.05);
    EXPECT_NEAR(j["spacing"][0].get<double>(), 0.4, 0.05);
}

TEST(RealData, PlusReconstructedVolumeIsA3DVolumeDespiteItsListKind) {
    PHASECAST_REQUIRE_DATA("us-tracked-plus/SpinePhantomFreehandReconstructed.mha");
    // PLUS writes "Kinds = domain domain list" on this 3D volume; without per-frame fields it
    // is read as 3D.
    const auto s = io::readVolumeSequence(dataDir() / "us-tracked-plus/SpinePhantomFreehandReconstructed.mha");
    EXPECT_EQ(s.geometry.dims, ivec3(147, 106, 104));
    EXPECT_EQ(s.frameCount(), 1u);
    EXPECT_NEAR(s.geometry.origin.x, -74.5217, 1e-4);
    EXPECT_NEAR(s.geometry.spacing.z, 0.5, 1e-9);
    EXPECT_GT(s.valueRange().second, 100.0);
}
