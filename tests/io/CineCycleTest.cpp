// The cycle a cine's phases are fractions of (VolumeSequence::cycleMs), from the tags the file
// has: a Nominal Interval (0018,1062) or Heart Rate (0018,1088) states it, and a cine longer
// than one beat then wraps; R waves state it; a Frame Time alone gives only the clip's length,
// taken as one cycle and marked as assumed (cycleAssumed). Other readers with frame times (NIfTI
// pixdim[4], Slicer NRRD, videos) assume the same; a file without timing has no cycle.
#include "DicomFixtures.h"

#include "io/CardiacTiming.h"
#include "io/FramePhases.h"
#include "io/VolumeReader.h"
#include "io/nifti/NiftiWriter.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phasecast;

namespace {
fusion::VolumeSequence readCine(const test::UltrasoundCine& c, const std::string& name) {
    const auto dir = test::scratchDir("cine-cycle-" + name);
    test::writeUltrasoundCine(c, dir / "cine.dcm");
    return io::readVolumeSequence(dir / "cine.dcm");
}

test::UltrasoundCine cineOf(int frames, double frameTimeMs) {
    test::UltrasoundCine c;
    c.frames = frames;
    c.frameTimeMs = frameTimeMs;
    return c;
}
}  // namespace

TEST(CineCycle, AFrameTimeAloneTakesTheClipAsOneAssumedCycle) {
    const fusion::VolumeSequence seq = readCine(cineOf(10, 50.0), "frame-time");
    EXPECT_EQ(seq.phaseSource, fusion::PhaseSource::FileTiming);
    EXPECT_DOUBLE_EQ(seq.cycleMs, 500.0);
    EXPECT_TRUE(seq.cycleAssumed);
    for (int k = 0; k < 10; ++k) EXPECT_NEAR(seq.framePhases[k] * seq.cycleMs, 50.0 * k, 1e-9);
}

TEST(CineCycle, ANominalIntervalStatesTheCycleAndALongerClipWraps) {
    // 16 frames of 50 ms (800 ms) with a 600 ms R-R: more than one beat, not taken as one.
    test::UltrasoundCine c = cineOf(16, 50.0);
    c.nominalIntervalMs = 600;
    const fusion::VolumeSequence seq = readCine(c, "nominal");
    EXPECT_DOUBLE_EQ(seq.cycleMs, 600.0);
    EXPECT_FALSE(seq.cycleAssumed);
    for (int k = 0; k < 16; ++k) EXPECT_NEAR(seq.framePhases[k], std::fmod(50.0 * k, 600.0) / 600.0, 1e-9) << "frame " << k;
}

TEST(CineCycle, AHeartRateStatesTheCycle) {
    // 75 bpm: an 800 ms R-R over 10 frames of 50 ms (500 ms): part of a cycle.
    test::UltrasoundCine c = cineOf(10, 50.0);
    c.heartRate = 75;
    const fusion::VolumeSequence seq = readCine(c, "heart-rate");
    EXPECT_DOUBLE_EQ(seq.cycleMs, 800.0);
    EXPECT_FALSE(seq.cycleAssumed);
    for (int k = 0; k < 10; ++k) EXPECT_NEAR(seq.framePhases[k], 50.0 * k / 800.0, 1e-9);
    // With both, the Nominal Interval is the cycle (as for a gated series).
    c.nominalIntervalMs = 760;
    EXPECT_DOUBLE_EQ(readCine(c, "both").cycleMs, 760.0);
}

TEST(CineCycle, RWavesStateTheCycle) {
    test::UltrasoundCine c = cineOf(20, 50.0);
    c.rWavesMs = {100.0f, 900.0f};
    const fusion::VolumeSequence seq = readCine(c, "r-waves");
    EXPECT_DOUBLE_EQ(seq.cycleMs, 800.0);
    EXPECT_FALSE(seq.cycleAssumed);
}

TEST(CineCycle, OtherFrameTimesAssumeOneCycleAndNoTimingHasNone) {
    const auto dir = test::scratchDir("cine-cycle-nifti");
    fusion::VolumeSequence s;
    s.geometry.dims = {4, 3, 2};
    s.scalarType = fusion::ScalarType::UInt8;
    for (int f = 0; f < 5; ++f) s.frames.push_back(std::make_shared<std::vector<std::byte>>(s.bytesPerFrame(), std::byte(f)));
    s.setEvenPhases();
    io::writeNifti(s, dir / "untimed.nii");
    const fusion::VolumeSequence untimed = io::readVolumeSequence(dir / "untimed.nii");
    EXPECT_EQ(untimed.cycleMs, 0.0);
    EXPECT_FALSE(untimed.cycleAssumed);
    s.frameTimeMs = 40.0;
    io::writeNifti(s, dir / "timed.nii");
    const fusion::VolumeSequence timed = io::readVolumeSequence(dir / "timed.nii");
    EXPECT_NEAR(timed.cycleMs, 200.0, 1e-4);  // pixdim[4] is float32
    EXPECT_TRUE(timed.cycleAssumed);
}

TEST(CineCycle, TheCycleIsWhatThePhasesAreFractionsOf) {
    // cineCycleMs is the cycle cinePhases divides by, stated or assumed.
    const std::vector<double> starts = io::frameStartsFromVector({0.0, 30.0, 40.0, 30.0});
    EXPECT_DOUBLE_EQ(io::cineCycleMs(starts, 0.0), 100.0 + 100.0 / 3.0);
    EXPECT_DOUBLE_EQ(io::cineCycleMs(starts, 75.0), 800.0);
    EXPECT_EQ(io::cineCycleMs({0.0}, 0.0), 0.0);
    fusion::VolumeSequence seq;
    seq.frames.resize(4);
    io::assignCinePhases(seq, starts, 0.0);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(seq.framePhases[k] * seq.cycleMs, starts[k], 1e-9);
    EXPECT_TRUE(seq.cycleAssumed);
    io::assignCinePhases(seq, starts, 75.0);
    EXPECT_DOUBLE_EQ(seq.cycleMs, 800.0);
    EXPECT_FALSE(seq.cycleAssumed);
    // Timestamps with a heart rate or R peaks (PLUS): the cycle is theirs.
    ASSERT_TRUE(io::assignFramePhases(seq, {0.0, 0.1, 0.2, 0.3}, 0.0, {0.05, 0.85, 1.65}));
    EXPECT_NEAR(seq.cycleMs, 800.0, 1e-9);
    EXPECT_FALSE(seq.cycleAssumed);
}
