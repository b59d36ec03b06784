// 4D NRRD as teem, ITK and 3D Slicer write it: a `none` space direction for the time or list axis
// (first or last), a measurement frame (ignored for scalars, with a note), and Slicer's frame
// times ("axis N index values") as the frame phases.
#include "TestImages.h"

#include "io/InputError.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::test;

namespace {

// int16 samples 0, 1, 2, ... in file order.
std::string samples(int n) {
    std::string out;
    for (int i = 0; i < n; ++i) {
        const std::int16_t v = std::int16_t(i);
        out.append(reinterpret_cast<const char*>(&v), 2);
    }
    return out;
}

}  // namespace

TEST(NrrdSequence, TimeAxisLastWithMeasurementFrame) {
    const auto dir = scratchDir("nrrd-4d-time");
    writeBytes(dir / "time.nrrd", "NRRD0005\ntype: short\ndimension: 4\nspace: left-posterior-superior\nsizes: 3 2 2 4\n"
                                  "space directions: (1.5,0,0) (0,2,0) (0,0,3) none\nkinds: domain domain domain time\n"
                                  "measurement frame: (1,0,0) (0,1,0) (0,0,1)\nendian: little\nencoding: raw\n"
                                  "space origin: (10,20,30)\n\n" + samples(48));
    const auto seq = io::readVolumeSequence(dir / "time.nrrd");
    EXPECT_EQ(seq.geometry.dims, ivec3(3, 2, 2));
    ASSERT_EQ(seq.frameCount(), 4u);
    EXPECT_EQ(seq.geometry.spacing, dvec3(1.5, 2.0, 3.0));
    EXPECT_EQ(seq.geometry.origin, dvec3(10.0, 20.0, 30.0));
    EXPECT_EQ(seq.value(3, 11), 47.0);  // the last sample of the last frame
    EXPECT_EQ(seq.value(1, 0), 12.0);
    ASSERT_EQ(seq.readReport.notes.size(), 1u);
    EXPECT_EQ(seq.readReport.notes[0], "measurement frame ignored (scalar data)");
    EXPECT_EQ(seq.readReport.path, "NRRD (raw), frames on axis 3 (time)");
}

TEST(NrrdSequence, SlicerListAxisFirstWithFrameTimes) {
    const auto dir = scratchDir("nrrd-4d-slicer");
    const std::string header = "NRRD0004\ntype: short\ndimension: 4\nspace: right-anterior-superior\nsizes: 4 3 2 2\n"
                               "space directions: none (1.5,0,0) (0,2,0) (0,0,3)\nkinds: list domain domain domain\n"
                               "measurement frame: (1,0,0) (0,1,0) (0,0,1)\nendian: little\nencoding: raw\n"
                               "space origin: (10,20,30)\naxis 0 index type:=numeric\naxis 0 quantity:=time\n";
    writeBytes(dir / "ms.seq.nrrd", header + "axis 0 index values:=100 140 180 220\naxis 0 unit:=ms\n\n" + samples(48));
    const auto seq = io::readVolumeSequence(dir / "ms.seq.nrrd");
    EXPECT_EQ(seq.geometry.dims, ivec3(3, 2, 2));
    ASSERT_EQ(seq.frameCount(), 4u);
    EXPECT_EQ(seq.geometry.origin, dvec3(-10.0, -20.0, 30.0));  // RAS -> LPS
    EXPECT_EQ(seq.value(2, 0), 2.0);  // frames are the fastest axis
    EXPECT_EQ(seq.value(2, 1), 6.0);
    EXPECT_EQ(seq.phaseSource, fusion::PhaseSource::FileTiming);
    EXPECT_NEAR(seq.frameTimeMs, 40.0, 1e-12);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(seq.framePhases[std::size_t(k)], k * 40.0 / 160.0, 1e-12);

    // Seconds, Slicer's default unit; and times that go back are refused.
    writeBytes(dir / "s.seq.nrrd", header + "axis 0 index values:=0 0.05 0.1 0.15\n\n" + samples(48));
    EXPECT_NEAR(io::readVolumeSequence(dir / "s.seq.nrrd").frameTimeMs, 50.0, 1e-9);
    writeBytes(dir / "back.seq.nrrd", header + "axis 0 index values:=0 0.05 0.04 0.15\n\n" + samples(48));
    try {
        io::readVolumeSequence(dir / "back.seq.nrrd");
        ADD_FAILURE() << "frame times that go back were accepted";
    } catch (const io::InputError& e) {
        EXPECT_EQ(e.field(), "axis 0 index values");
    }
}
