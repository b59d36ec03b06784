// The real DICOM samples in PHASECAST_DATA_DIR (skipped when absent): a palette-colour RLE echo
// with colour Doppler, and a monochrome MR cine.
#include "support/TestData.h"

#include "io/dicom/DicomReader.h"
#include "io/VolumeReader.h"

#include <gtest/gtest.h>

using namespace phasecast;

TEST(DicomRealData, EchoPaletteRleDecodesToRgb) {
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    const auto file = test::dataDir() / "us-2d-echo/US-PAL-8-10x-echo.dcm";
    EXPECT_EQ(io::volumeFormatOf(file), "DICOM");
    const fusion::VolumeSequence seq = io::readVolumeSequence(file);
    ASSERT_EQ(seq.frameCount(), 10u);
    EXPECT_EQ(seq.geometry.dims, ivec3(600, 430, 1));
    EXPECT_EQ(seq.scalarType, fusion::ScalarType::UInt8);
    ASSERT_EQ(seq.components, 3);
    EXPECT_FALSE(seq.spatiallyCalibrated);  // no Pixel Spacing, no ultrasound regions
    EXPECT_DOUBLE_EQ(seq.geometry.spacing.x, 1.0);

    // Colour Doppler (and the ECG trace) are coloured; the B-mode sector is gray. Most pixels of
    // a palette echo are gray, but thousands must be coloured in every frame.
    for (std::size_t f = 0; f < seq.frameCount(); ++f) {
        const auto& px = *seq.frames[f];
        std::size_t colored = 0, grayNonBlack = 0;
        for (std::size_t i = 0; i < seq.geometry.voxelCount(); ++i) {
            const auto r = int(px[3 * i]), g = int(px[3 * i + 1]), b = int(px[3 * i + 2]);
            if (r != g && g != b && r != b) ++colored;
            if (r == g && g == b && r > 40) ++grayNonBlack;
        }
        EXPECT_GT(colored, 1000u) << "frame " << f;
        EXPECT_GT(grayNonBlack, 10000u) << "frame " << f;
    }

    // 76 ms frames (Frame Time), and no Heart Rate, Nominal Interval, Trigger Time or R Wave
    // Time Vector in the file: the cine is taken as one cycle of 10 frames, 760 ms, and says
    // that this is assumed (the ECG trace burnt into the frames is not read).
    EXPECT_EQ(seq.phaseSource, fusion::PhaseSource::FileTiming);
    EXPECT_DOUBLE_EQ(seq.frameTimeMs, 76.0);
    for (int k = 0; k < 10; ++k) EXPECT_NEAR(seq.framePhases[k], k / 10.0, 1e-12);
    EXPECT_NEAR(seq.cycleMs, 760.0, 1e-9);
    EXPECT_TRUE(seq.cycleAssumed);
}

TEST(DicomRealData, MrCineHas16FramesFromItsFrameTime) {
    PHASECAST_REQUIRE_DATA("mr-2dt-cine/MR-MONO2-8-16x-heart.dcm");
    const fusion::VolumeSequence seq = io::readDicom(test::dataDir() / "mr-2dt-cine/MR-MONO2-8-16x-heart.dcm");
    ASSERT_EQ(seq.frameCount(), 16u);
    EXPECT_EQ(seq.geometry.dims, ivec3(256, 256, 1));
    EXPECT_EQ(seq.components, 1);
    EXPECT_EQ(seq.scalarType, fusion::ScalarType::UInt8);
    EXPECT_NEAR(seq.geometry.spacing.z, 10.0, 1e-9);  // Slice Thickness
    EXPECT_NEAR(seq.frameTimeMs, 69.47, 1e-9);
    EXPECT_EQ(seq.phaseSource, fusion::PhaseSource::FileTiming);
    // Start times k * 69.47 ms (Frame Time (0018,1063), the Frame Increment Pointer's tag) over
    // one cycle of 16 * 69.47 ms: the file has no Heart Rate, Nominal Interval or Trigger Time,
    // so nothing says the 16 frames are one beat, and the cycle is marked as assumed.
    for (int k = 0; k < 16; ++k) EXPECT_NEAR(seq.framePhases[k], k * 69.47 / (16 * 69.47), 1e-12);
    EXPECT_NEAR(seq.cycleMs, 16 * 69.47, 1e-9);
    EXPECT_TRUE(seq.cycleAssumed);
    for (int k = 0; k < 16; ++k) EXPECT_NEAR(seq.framePhases[k] * seq.cycleMs, k * 69.47, 1e-9) << "frame " << k << "'s time";
    // The heart moves: consecutive frames differ.
    EXPECT_NE(*seq.frames[0], *seq.frames[5]);
    EXPECT_GT(seq.valueRange().second, 100.0);
}
