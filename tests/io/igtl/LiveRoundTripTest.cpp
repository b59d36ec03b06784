// Round trip through the network: `phasecast replay` of each real PLUS sequence ->
// `phasecast receive --record`: the recording equals the source frame for frame (pixels byte
// for byte, every transform with its status, matrices to the float32 of the protocol,
// timestamps to the protocol's 32-bit fraction of a second), and the image poses are the source's Image -> Reference chain.
#include "LiveTestSupport.h"

#include "apps/ChildProcess.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "support/TestData.h"

#include <cmath>

namespace phasecast {
namespace {

using namespace std::chrono_literals;

struct Case {
    const char* sequence;
    const char* config;  // empty: no calibration, images unposed
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.sequence; }

class LiveRoundTrip : public ::testing::TestWithParam<Case> {};

void expectMatrixNear(const dmat4& got, const dmat4& want, const std::string& what) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            ASSERT_NEAR(got[c][r], want[c][r], 1e-5 * std::max(1.0, std::abs(want[c][r]))) << what << " row " << r << " column " << c;
}

TEST_P(LiveRoundTrip, RecordingEqualsTheReplayedSequence) {
    const Case k = GetParam();
    PHASECAST_REQUIRE_DATA(std::string("us-tracked-plus/") + k.sequence);
    const auto source = test::dataDir() / "us-tracked-plus" / k.sequence;
    const std::string config = *k.config ? (test::dataDir() / "us-tracked-plus/config" / k.config).string() : "";
    const auto dir = test::scratchDir(std::string("roundtrip-") + k.sequence);
    const auto recording = dir / "recorded.igs.mha";
    const int port = test::freePort();
    test::ChildProcess replay(std::string(PHASECAST_BINARY) + " replay '" + source.string() + "' --igtl-listen " + std::to_string(port) +
                                  " --rate 0 --wait 20" + (config.empty() ? "" : " --calibration '" + config + "'"),
                              (dir / "replay.txt").string());
    ASSERT_TRUE(test::waitForText((dir / "replay.txt").string(), "waiting for a peer", 20s));
    test::ChildProcess receive(std::string(PHASECAST_BINARY) + " receive igtl://127.0.0.1:" + std::to_string(port) + " --until-closed --record '" +
                                   recording.string() + "'",
                               (dir / "receive.txt").string());
    const test::ChildResult r = replay.wait(30s);
    const test::ChildResult v = receive.wait(30s);
    ASSERT_TRUE(r.finished && v.finished) << r.output << v.output;
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ASSERT_EQ(v.exitCode, 0) << v.output;

    io::TrackedSequenceOptions options;
    options.calibration = config;
    const fusion::TrackedSequence sent = io::readTrackedSequence(source, options);
    const fusion::TrackedSequence got = io::readTrackedSequence(recording);
    ASSERT_EQ(got.frames.size(), sent.frames.size()) << v.output;
    ASSERT_EQ(got.images.geometry.dims, sent.images.geometry.dims);
    for (std::size_t f = 0; f < sent.frames.size(); ++f) {
        SCOPED_TRACE("frame " + std::to_string(f));
        ASSERT_TRUE(*got.images.frames[f] == *sent.images.frames[f]) << "pixels differ";
        // The header's 32-bit fraction of a second: to about 20 ns.
        EXPECT_NEAR(got.frames[f].timestampSeconds, sent.frames[f].timestampSeconds, 5e-8);
        for (const auto& [name, t] : sent.frames[f].transforms) {
            const auto it = got.frames[f].transforms.find(name);
            const bool recordedOk = it != got.frames[f].transforms.end() && it->second.ok;
            ASSERT_EQ(recordedOk, t.ok) << name;
            if (t.ok) expectMatrixNear(it->second.toFromFrom, t.toFromFrom, name);
        }
        bool sentOk = false, gotOk = false;
        const auto want = sent.worldFromIndex(f, "Reference", &sentOk);
        const auto have = got.worldFromIndex(f, "Reference", &gotOk);
        ASSERT_EQ(bool(have && gotOk), bool(want && sentOk));
        if (want && sentOk) expectMatrixNear(*have, *want, "ImageToReference");
    }
}

INSTANTIATE_TEST_SUITE_P(RealPlusSequences, LiveRoundTrip,
                         ::testing::Values(Case{"SpinePhantomFreehand.igs.mha", "PlusDeviceSet_SpinePhantomFreehandReconstructionOnly.xml"},
                                           Case{"NwirePhantomFreehand.igs.mha", "PlusDeviceSet_NwirePhantomFreehand_vtkVolumeReconstructorTest2.xml"},
                                           Case{"BoneUltrasound_L14.igs.mha", ""}),
                         [](const auto& info) { return std::string(info.param.sequence).substr(0, std::string(info.param.sequence).find('.')); });

}  // namespace
}  // namespace phasecast
