// A real ECG through the network: `phasecast replay --ecg` sends MIT-BIH record 100 beside a
// replayed PLUS sequence, a sample a SENSOR message at its own time from the first frame's
// timestamp on; the R peaks detected live here (io::LiveEcg) are the cardiologists' beats:
// every annotated beat found within 20 ms and no other.
#include "LiveTestSupport.h"

#include "apps/ChildProcess.h"
#include "io/ecg/WfdbRecord.h"
#include "io/igtl/LiveEcg.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "support/TestData.h"

#include <cmath>

namespace phasecast {
namespace {

using namespace std::chrono_literals;

TEST(LiveEcg, ReplayedRecord100GivesItsAnnotatedBeatsLive) {
    PHASECAST_REQUIRE_DATA("ecg-mitbih/100.hea");
    PHASECAST_REQUIRE_DATA("us-tracked-plus/SpinePhantomFreehand.igs.mha");
    const auto source = test::dataDir() / "us-tracked-plus/SpinePhantomFreehand.igs.mha";
    const auto dir = test::scratchDir("live-ecg");
    const int port = test::freePort();
    // 100 frames of the sequence (looped) span about 9.5 s of its timestamps: the ECG goes with them.
    test::ChildProcess replay(std::string(PHASECAST_BINARY) + " replay '" + source.string() + "' --igtl-listen " + std::to_string(port) +
                                  " --rate 0 --loop --frames 100 --wait 20 --ecg '" + (test::dataDir() / "ecg-mitbih/100.hea").string() + "'",
                              (dir / "replay.txt").string());
    ASSERT_TRUE(test::waitForText((dir / "replay.txt").string(), "waiting for a peer", 20s));
    auto receiver = io::IgtlReceiver::connect("127.0.0.1", port);
    auto ring = receiver->subscribe(1 << 16, "ECG", io::IgtlReceiver::Kinds::NotImages);
    io::LiveEcg ecg;
    std::size_t samples = 0;
    const auto until = std::chrono::steady_clock::now() + 30s;
    while (replay.running() && std::chrono::steady_clock::now() < until)
        for (const auto& m : ring->waitTake(20ms)) samples += (ecg.add(m), 1);
    for (const auto& m : ring->takeAll()) samples += (ecg.add(m), 1);
    ASSERT_EQ(replay.wait(5s).exitCode, 0);
    EXPECT_EQ(receiver->status().dropped, 0u);
    EXPECT_DOUBLE_EQ(ecg.sampleRateHz(), 360.0);

    const double start = io::readTrackedSequence(source).frames.front().timestampSeconds;
    const double sent = double(samples) / 360.0;
    ASSERT_GT(sent, 8.0) << samples << " samples";
    // The beats the detector can have reported by the end: those more than its latency before it.
    std::vector<double> truth;
    for (const io::EcgAnnotation& a : io::readWfdbAnnotations(test::dataDir() / "ecg-mitbih/100.atr", 360.0))
        if (a.isBeat && a.seconds > 0.5 && a.seconds < sent - 0.5) truth.push_back(a.seconds);
    ASSERT_GE(truth.size(), 8u);
    std::size_t found = 0, extra = 0;
    for (double p : ecg.peaks()) {
        const double t = p - start;
        if (t <= 0.5 || t >= sent - 0.5) continue;
        const bool match = std::any_of(truth.begin(), truth.end(), [&](double b) { return std::abs(b - t) <= 0.020; });
        match ? ++found : ++extra;
    }
    EXPECT_EQ(found, truth.size()) << "beats missed";
    EXPECT_EQ(extra, 0u) << "peaks that are no annotated beat";
}

}  // namespace
}  // namespace phasecast
