// An ultrasound cine written with GDCM carrying a Sequence of Ultrasound Regions (0018,6011),
// a Frame Time Vector (0018,1065), R Wave Time Vector (0018,6060) and Heart Rate (0018,1088):
// the reader takes the pixel size from the 2D tissue region in cm (and says so), keeps every
// region's bounds, and puts the frames at their phase from the R waves (frames of a second
// beat get that beat's phase). The header reader sees the same regions (one parser), bounds,
// format, data type and units included, for the fan search to start from.
#include "io/dicom/DicomHeader.h"
#include "io/dicom/DicomUltrasoundRegions.h"
#include "io/InputError.h"
#include "io/VolumeReader.h"
#include "DicomFixtures.h"
#include "support/TestData.h"

using namespace phasecast;

namespace {

using Region = test::UltrasoundRegionSpec;

// 40 x 30 px, 10 frames at 0, 50, ..., 450 ms (Frame Time Vector).
void writeEcho(const std::filesystem::path& file, const std::vector<Region>& regions, const std::vector<float>& rWavesMs,
               int heartRate) {
    test::UltrasoundCine c;
    c.regions = regions;
    c.frameTimeVectorMs.assign(std::size_t(c.frames), 50.0);
    c.frameTimeVectorMs[0] = 0.0;
    c.rWavesMs = rWavesMs;
    c.heartRate = heartRate;
    test::writeUltrasoundCine(c, file);
}

}  // namespace

TEST(DicomUltrasoundRegions, PixelSizeAndBoundsComeFromTheTissueRegionInCm) {
    const auto dir = test::scratchDir("us-regions");
    // A spectral (Doppler) region in cm/s and seconds first, then the 2D tissue region in cm.
    writeEcho(dir / "echo.dcm", {{0, 20, 39, 29, 3, 3, 4, 0.01}, {2, 1, 37, 18, 1, 1, 3, 0.03}}, {120.0f, 420.0f}, 0);
    const io::UltrasoundCineFields f = io::readUltrasoundCineFields(dir / "echo.dcm");
    ASSERT_EQ(f.regions.size(), 2u);
    const auto r = io::calibratingRegion(f.regions);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->bounds.x0, 2);
    EXPECT_EQ(r->bounds.y0, 1);
    EXPECT_EQ(r->bounds.x1, 37);
    EXPECT_EQ(r->bounds.y1, 18);
    EXPECT_EQ(r->dataType, 1);
    const fusion::VolumeSequence seq = io::readVolumeSequence(dir / "echo.dcm");
    EXPECT_TRUE(seq.spatiallyCalibrated);
    EXPECT_NEAR(seq.geometry.spacing.x, 0.3, 1e-9);  // 0.03 cm
    EXPECT_NEAR(seq.geometry.spacing.y, 0.3, 1e-9);
    fusion::VolumeSequence copy = seq;
    const std::string note = io::applyUltrasoundCineFields(f, copy, dir / "echo.dcm");
    EXPECT_NE(note.find("(0018,6011)"), std::string::npos) << note;
    EXPECT_NE(note.find("0.3000 x 0.3000"), std::string::npos) << note;
}

TEST(DicomUltrasoundRegions, TheHeaderReaderKeepsEveryRegionWithItsBoundsFormatAndUnits) {
    const auto dir = test::scratchDir("us-regions-header");
    // A 2D tissue region in cm, then a colour-flow region in cm, then a spectral one (cm/s over s).
    writeEcho(dir / "echo.dcm", {{3, 2, 36, 17, 1, 1, 3, 0.025}, {10, 4, 30, 15, 1, 2, 3, 0.05}, {0, 20, 39, 29, 3, 3, 4, 0.01}},
              {}, 0);
    const io::DicomHeader h = io::readDicomHeader(dir / "echo.dcm");
    ASSERT_EQ(h.ultrasoundRegions.size(), 3u);
    const io::UltrasoundRegion& tissue = h.ultrasoundRegions[0];
    EXPECT_EQ(tissue.bounds.x0, 3);
    EXPECT_EQ(tissue.bounds.y0, 2);
    EXPECT_EQ(tissue.bounds.x1, 36);
    EXPECT_EQ(tissue.bounds.y1, 17);
    EXPECT_EQ(tissue.spatialFormat, io::us_region::SpatialFormat2D);
    EXPECT_EQ(tissue.dataType, io::us_region::DataTypeTissue);
    EXPECT_EQ(tissue.unitsX, io::us_region::UnitsCm);
    EXPECT_EQ(tissue.unitsY, io::us_region::UnitsCm);
    EXPECT_DOUBLE_EQ(tissue.deltaX, 0.025);
    EXPECT_DOUBLE_EQ(tissue.deltaY, 0.025);
    const io::UltrasoundRegion& flow = h.ultrasoundRegions[1];
    EXPECT_EQ(flow.bounds.x0, 10);
    EXPECT_EQ(flow.bounds.y1, 15);
    EXPECT_EQ(flow.dataType, 2);
    const io::UltrasoundRegion& spectral = h.ultrasoundRegions[2];
    EXPECT_EQ(spectral.bounds.y0, 20);
    EXPECT_EQ(spectral.bounds.x1, 39);
    EXPECT_EQ(spectral.spatialFormat, 3);
    EXPECT_EQ(spectral.unitsX, io::us_region::UnitsSeconds);
    // The pixel size is the first 2D region's in cm (0.025 cm = 0.25 mm), and says where it came from.
    ASSERT_TRUE(h.pixelSpacing);
    EXPECT_NEAR(h.pixelSpacing->x, 0.25, 1e-12);
    EXPECT_NEAR(h.pixelSpacing->y, 0.25, 1e-12);
    EXPECT_NE(h.pixelSpacingSource.find("0018,6011"), std::string::npos) << h.pixelSpacingSource;
    // The fan's region: the 2D tissue one, not the colour-flow box inside it nor the spectrum.
    const auto image = io::imageRegion(h.ultrasoundRegions);
    ASSERT_TRUE(image);
    EXPECT_EQ(image->bounds.x0, 3);
    EXPECT_EQ(image->bounds.x1, 36);
    EXPECT_FALSE(io::imageRegion({spectral}));
    EXPECT_EQ(io::imageRegion({flow, spectral})->dataType, 2);  // a 2D region of another data type, failing tissue
    // The cine reader's fields are the same regions.
    const io::UltrasoundCineFields f = io::readUltrasoundCineFields(dir / "echo.dcm");
    ASSERT_EQ(f.regions.size(), 3u);
    EXPECT_EQ(f.regions[2].bounds.x1, spectral.bounds.x1);
    EXPECT_EQ(f.regions[0].bounds.y1, tissue.bounds.y1);
}

TEST(DicomUltrasoundRegions, ARegionWithReversedBoundsIsRefusedNamingTheSequence) {
    const auto dir = test::scratchDir("us-regions-reversed");
    writeEcho(dir / "echo.dcm", {{30, 2, 10, 17, 1, 1, 3, 0.03}}, {}, 0);
    try {
        io::readDicomHeader(dir / "echo.dcm");
        FAIL() << "a region whose max X lies before its min X was accepted";
    } catch (const io::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("(0018,6011)"), std::string::npos) << e.what();
    }
}

TEST(DicomUltrasoundRegions, WithoutAScaleTheNoteIsAWarning) {
    const auto dir = test::scratchDir("us-regions-none");
    writeEcho(dir / "echo.dcm", {}, {}, 0);
    fusion::VolumeSequence seq = io::readVolumeSequence(dir / "echo.dcm");
    EXPECT_FALSE(seq.spatiallyCalibrated);
    const std::string note = io::applyUltrasoundCineFields(io::readUltrasoundCineFields(dir / "echo.dcm"), seq, dir / "echo.dcm");
    EXPECT_NE(note.find("warning"), std::string::npos) << note;
    EXPECT_NE(note.find("1 mm per pixel"), std::string::npos) << note;
}

TEST(DicomUltrasoundRegions, RWavesPlaceFramesInTheCycleByRPeak) {
    const auto dir = test::scratchDir("us-rwaves");
    // Frames at 0, 50, ..., 450 ms; R waves at 120 and 420 ms (R-R 300 ms). Before the first R
    // the first interval is extended back: 0 ms is (0 - 120 + 300) / 300 = 0.6 of the beat.
    const std::vector<double> expected = {0.6, 0.7 + 1.0 / 15, 0.9 + 1.0 / 30, 0.1, 0.2 + 1.0 / 15,
                                          0.4 + 1.0 / 30, 0.6, 0.7 + 1.0 / 15, 0.9 + 1.0 / 30, 0.1};
    writeEcho(dir / "two.dcm", {}, {120.0f, 420.0f}, 0);
    const fusion::VolumeSequence two = io::readVolumeSequence(dir / "two.dcm");
    ASSERT_EQ(two.framePhases.size(), 10u);
    for (std::size_t k = 0; k < 10; ++k) EXPECT_NEAR(two.framePhases[k], expected[k], 1e-6) << "frame " << k;
    EXPECT_EQ(two.phaseSource, fusion::PhaseSource::FileTiming);
    // One R wave with the heart rate (200 bpm: 300 ms) gives the same phases.
    writeEcho(dir / "one.dcm", {}, {120.0f}, 200);
    const fusion::VolumeSequence one = io::readVolumeSequence(dir / "one.dcm");
    for (std::size_t k = 0; k < 10; ++k) EXPECT_NEAR(one.framePhases[k], expected[k], 1e-6) << "frame " << k;
    // Without R waves the cine is one cycle: 10 frames of 50 ms, so frame 3 is at 150 / 500.
    writeEcho(dir / "none.dcm", {}, {}, 0);
    const fusion::VolumeSequence none = io::readVolumeSequence(dir / "none.dcm");
    EXPECT_NEAR(none.framePhases[3], 0.3, 1e-9);
}
