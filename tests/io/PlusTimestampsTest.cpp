// A PLUS sequence's frame times (Seq_FrameNNNN_Timestamp) give its frame phases and its cycle,
// whether it is opened as a volume sequence (`phasecast render FILE.igs.mha`, which read them
// not at all: evenly spaced, no frame time) or as a tracked plane without a heart rate (evenly
// spaced too): the cine rule over the times since the first frame, one cycle over the sweep,
// assumed. A heart rate or R peaks still place them by timestamps; times that do not increase
// leave them evenly spaced; a frame without a timestamp is refused either way.
#include "TestImages.h"

#include "io/InputError.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

using namespace phasecast;
using namespace phasecast::test;

namespace {
// A 3-frame 2x2 PLUS sequence with these timestamps (none where empty strings).
std::filesystem::path writeSweep(const std::string& name, const std::vector<std::string>& timestamps) {
    const auto dir = scratchDir("plus-timestamps-" + name);
    std::string header = "ObjectType = Image\nNDims = 3\nDimSize = 2 2 3\nKinds = domain domain list\nElementType = MET_UCHAR\n";
    for (std::size_t f = 0; f < timestamps.size(); ++f)
        if (!timestamps[f].empty()) header += "Seq_Frame000" + std::to_string(f) + "_Timestamp = " + timestamps[f] + "\n";
    header += "Seq_Frame0000_ImageStatus = OK\n";
    writeBytes(dir / "sweep.igs.mha", header + "ElementDataFile = LOCAL\n" + std::string(12, '\x05'));
    return dir / "sweep.igs.mha";
}
}  // namespace

TEST(PlusTimestamps, GiveThePhasesOfASweepOpenedAsAVolumeOrAsATrackedPlane) {
    // 1.0, 1.1, 1.4 s: starts 0, 100, 400 ms, a mean step of 200 ms, a cycle of 600 ms (assumed).
    const auto file = writeSweep("uneven", {"1.0", "1.1", "1.4"});
    for (const fusion::VolumeSequence& s : {io::readVolumeSequence(file), io::readTrackedSequence(file).images}) {
        EXPECT_EQ(s.phaseSource, fusion::PhaseSource::FileTiming);
        EXPECT_NEAR(s.frameTimeMs, 200.0, 1e-9);
        EXPECT_NEAR(s.cycleMs, 600.0, 1e-9);
        EXPECT_TRUE(s.cycleAssumed);
        ASSERT_EQ(s.framePhases.size(), 3u);
        EXPECT_NEAR(s.framePhases[0], 0.0, 1e-12);
        EXPECT_NEAR(s.framePhases[1], 100.0 / 600.0, 1e-9);
        EXPECT_NEAR(s.framePhases[2], 400.0 / 600.0, 1e-9);
    }
    // A heart rate places them by their times in its cycle, which is stated.
    io::TrackedSequenceOptions options;
    options.heartRateBpm = 120.0;  // 500 ms
    const fusion::TrackedSequence t = io::readTrackedSequence(file, options);
    EXPECT_EQ(t.images.phaseSource, fusion::PhaseSource::Timestamps);
    EXPECT_NEAR(t.images.framePhases[2], 400.0 / 500.0, 1e-9);
    EXPECT_NEAR(t.images.cycleMs, 500.0, 1e-9);
    EXPECT_FALSE(t.images.cycleAssumed);
}

TEST(PlusTimestamps, TimesThatDoNotIncreaseLeaveThePhasesEven) {
    const fusion::VolumeSequence s = io::readVolumeSequence(writeSweep("flat", {"2.0", "2.0", "2.5"}));
    EXPECT_EQ(s.phaseSource, fusion::PhaseSource::EvenlySpaced);
    EXPECT_EQ(s.cycleMs, 0.0);
    EXPECT_NEAR(s.framePhases[1], 1.0 / 3.0, 1e-12);
}

TEST(PlusTimestamps, AFrameWithoutOneIsRefusedAsAVolumeToo) {
    try {
        io::readVolumeSequence(writeSweep("missing", {"1.0", "", "1.2"}));
        FAIL() << "expected InputError";
    } catch (const io::InputError& e) {
        EXPECT_EQ(e.field(), "Seq_Frame0001_Timestamp");
    }
}

TEST(PlusTimestamps, TheSpineSweepIsTimedByItsHeader) {
    PHASECAST_REQUIRE_DATA("us-tracked-plus/SpinePhantomFreehand.igs.mha");
    const auto file = dataDir() / "us-tracked-plus/SpinePhantomFreehand.igs.mha";
    // The timestamps as written, read here from the header's text.
    std::ifstream in(file, std::ios::binary);
    std::string line;
    std::vector<double> times;
    const std::regex timestamp(R"(^Seq_Frame(\d+)_Timestamp = ([0-9.eE+-]+))");
    while (std::getline(in, line) && line.rfind("ElementDataFile", 0) != 0) {
        std::smatch m;
        if (std::regex_search(line, m, timestamp)) times.push_back(std::stod(m[2]));
    }
    ASSERT_EQ(times.size(), 21u);
    const fusion::VolumeSequence s = io::readVolumeSequence(file);
    EXPECT_EQ(s.phaseSource, fusion::PhaseSource::FileTiming);
    EXPECT_NEAR(s.frameTimeMs, 1000.0 * (times.back() - times.front()) / 20.0, 1e-9);
    EXPECT_TRUE(s.cycleAssumed);
    for (std::size_t k = 0; k < times.size(); ++k)
        EXPECT_NEAR(s.framePhases[k] * s.cycleMs, 1000.0 * (times[k] - times[0]), 1e-6) << "frame " << k;
}
