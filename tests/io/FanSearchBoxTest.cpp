// Fan detection starts from the DICOM ultrasound region (io/dicom/FanSearchBox): an echo cine written
// with GDCM whose tissue region (0018,6011) has a scan beside a varying block touching it (a colour
// bar, an ECG strip): the search box is the region's bounds, and the fan detected inside it stays
// in the region, while over the whole image it takes the block in.
#include "io/dicom/FanSearchBox.h"
#include "io/VolumeReader.h"
#include "DicomFixtures.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace phasecast;

namespace {
constexpr int Columns = 60, Rows = 40, Frames = 10;

// A fan (apex at column 20 of the top row, +-35 degrees, 38 px deep) cut to the region's columns
// 4-35, and a block (columns 36-50, rows 22-32) touching its right edge, change from frame to
// frame; the rest is 0.
std::vector<char> echoPixels() {
    std::vector<char> pixels(std::size_t(Columns) * Rows * Frames, 0);
    for (int f = 0; f < Frames; ++f)
        for (int y = 0; y < Rows; ++y)
            for (int x = 0; x < Columns; ++x) {
                const double angle = std::abs(std::atan2(double(x - 20), double(y))) * 180.0 / 3.14159265358979323846;
                const bool scan = x >= 4 && x <= 35 && angle <= 35.0 && std::hypot(x - 20.0, double(y)) <= 38.0;
                const bool block = x >= 36 && x <= 50 && y >= 22 && y <= 32;
                if (scan || block) pixels[(std::size_t(f) * Rows + y) * Columns + x] = char(30 + (x * 13 + y * 7 + f * 37) % 200);
            }
    return pixels;
}

// One 2D tissue region in cm (columns 4-35, all rows), frames 40 ms apart.
void writeEcho(const std::filesystem::path& file) {
    test::UltrasoundCine c;
    c.columns = Columns;
    c.rows = Rows;
    c.frames = Frames;
    c.studyUid = "1.2.826.0.1.3680043.2.1125.97";
    c.frameTimeMs = 40.0;
    c.regions = {{4, 0, 35, 39, 1, 1, 3, 0.03}};
    c.pixels = echoPixels();
    test::writeUltrasoundCine(c, file);
}
}  // namespace

TEST(FanSearchBox, TheDicomTissueRegionBoundsTheFanDetection) {
    const auto dir = test::scratchDir("fan-search-box");
    writeEcho(dir / "echo.dcm");
    const fusion::PixelBox box = io::fanSearchBox(dir / "echo.dcm");
    EXPECT_EQ(box.x0, 4);
    EXPECT_EQ(box.y0, 0);
    EXPECT_EQ(box.x1, 35);
    EXPECT_EQ(box.y1, 39);

    const fusion::VolumeSequence seq = io::readVolumeSequence(dir / "echo.dcm");
    ASSERT_EQ(seq.geometry.dims.x, Columns);
    fusion::FanDetectionOptions inRegion;
    inRegion.searchBox = box;
    const auto cropped = fusion::detectFan(seq, inRegion);
    ASSERT_TRUE(cropped);
    EXPECT_GE(cropped->bounds.x0, 4);
    EXPECT_LE(cropped->bounds.x1, 35);  // the block beside the scan stays out
    const auto whole = fusion::detectFan(seq);
    ASSERT_TRUE(whole);
    EXPECT_GT(whole->bounds.x1, 40) << "without the region the touching block joins the fan (the crop is what keeps it out)";

    // Files without regions search the whole image.
    std::ofstream(dir / "notes.txt") << "not a DICOM file";
    const fusion::PixelBox none = io::fanSearchBox(dir / "notes.txt");
    EXPECT_LT(none.x1, none.x0);
}
