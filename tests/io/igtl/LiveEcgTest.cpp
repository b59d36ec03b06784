// A real ECG through the network: `phasecast replay --ecg` sends MIT-BIH record 100 beside a
// replayed PLUS sequence, a sample a SENSOR message at its own time from the first frame's
// timestamp on; the R peaks detected live here (io::LiveEcg) are the cardiologists' beats:
// every annotated beat found within 20 ms and no other. Recorded by `phasecast receive --record`,
// the same ECG and R peaks come back from the PLUS sequence (its custom frame fields).
#include "LiveTestSupport.h"

#include "apps/ChildProcess.h"
#include "io/igtl/TrackedFrameAssembler.h"
#include "io/ecg/WfdbRecord.h"
#include "io/igtl/LiveEcg.h"
#include "io/InputError.h"
#include "io/TextFields.h"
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

// The annotated beats of record 100 more than `margin` seconds inside (0, seconds).
std::vector<double> annotatedBeats(double seconds, double margin) {
    std::vector<double> truth;
    for (const io::EcgAnnotation& a : io::readWfdbAnnotations(test::dataDir() / "ecg-mitbih/100.atr", 360.0))
        if (a.isBeat && a.seconds > margin && a.seconds < seconds - margin) truth.push_back(a.seconds);
    return truth;
}

TEST(LiveEcg, ARecordingHoldsTheEcgSamplesAndTheDetectedBeats) {
    PHASECAST_REQUIRE_DATA("ecg-mitbih/100.hea");
    PHASECAST_REQUIRE_DATA("us-tracked-plus/SpinePhantomFreehand.igs.mha");
    const auto source = test::dataDir() / "us-tracked-plus/SpinePhantomFreehand.igs.mha";
    const auto dir = test::scratchDir("live-ecg-record");
    const auto recording = dir / "recorded.igs.mha";
    const int port = test::freePort();
    test::ChildProcess replay(std::string(PHASECAST_BINARY) + " replay '" + source.string() + "' --igtl-listen " + std::to_string(port) +
                                  " --rate 0 --loop --frames 100 --wait 20 --ecg '" + (test::dataDir() / "ecg-mitbih/100.hea").string() + "'",
                              (dir / "replay.txt").string());
    ASSERT_TRUE(test::waitForText((dir / "replay.txt").string(), "waiting for a peer", 20s));
    test::ChildProcess receive(std::string(PHASECAST_BINARY) + " receive igtl://127.0.0.1:" + std::to_string(port) + " --until-closed --record '" +
                                   recording.string() + "'",
                               (dir / "receive.txt").string());
    const test::ChildResult r = replay.wait(30s), v = receive.wait(30s);
    ASSERT_TRUE(r.finished && v.finished) << r.output << v.output;
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ASSERT_EQ(v.exitCode, 0) << v.output;

    const fusion::TrackedSequence got = io::readTrackedSequence(recording);
    ASSERT_EQ(got.frames.size(), 100u) << v.output;
    const double start = io::readTrackedSequence(source).frames.front().timestampSeconds;
    // Every sample sent, once, at its own time (sample i at start + i / 360) with its value.
    const io::EcgRecord record = io::readWfdbRecord(test::dataDir() / "ecg-mitbih/100.hea");
    ASSERT_GT(got.ecg.size(), 8u * 360u) << v.output;
    for (std::size_t i = 0; i < got.ecg.size(); ++i) {
        SCOPED_TRACE("sample " + std::to_string(i));
        ASSERT_NEAR(got.ecg[i].seconds, start + double(i) / 360.0, 2e-6);
        ASSERT_NEAR(got.ecg[i].millivolts, record.millivolts[0][i], 1e-5);
    }
    // The R peaks detected live: the cardiologists' beats of the span, each within 20 ms, no other.
    const double sent = double(got.ecg.size()) / 360.0;
    const std::vector<double> truth = annotatedBeats(sent, 0.5);
    ASSERT_GE(truth.size(), 8u);
    std::size_t found = 0, extra = 0;
    for (double p : got.rPeakSeconds) {
        const double t = p - start;
        if (t <= 0.5 || t >= sent - 0.5) continue;
        const bool match = std::any_of(truth.begin(), truth.end(), [&](double b) { return std::abs(b - t) <= 0.020; });
        match ? ++found : ++extra;
    }
    EXPECT_EQ(found, truth.size()) << "beats missed";
    EXPECT_EQ(extra, 0u) << "peaks that are no annotated beat";
    // Each frame's fields carry what came since the one before: the first frames carry samples.
    EXPECT_TRUE(got.frames.front().fields.count("EcgSamples") || got.frames[1].fields.count("EcgSamples"));
}

TEST(TrackedFrameAssembler, EcgStatusAndStringGoWithTheFrameOnOneLineEach) {
    io::TrackedFrameAssembler a;
    io::LiveMessage image;
    image.type = "IMAGE";
    image.device = "Image_Reference";
    image.timestampSeconds = 1.0;
    io::LiveImage content;
    content.pixels = std::make_shared<std::vector<std::byte>>(1);
    image.content = content;
    io::LiveMessage status;
    status.type = "STATUS";
    status.device = "Tracker";
    status.content = io::LiveStatus{2, 7, "Not Ready", "cable\nunplugged"};
    io::LiveMessage text;
    text.type = "STRING";
    text.device = "Note";
    text.content = io::LiveText{"start"};
    EXPECT_FALSE(a.add(status));
    EXPECT_FALSE(a.add(text));
    EXPECT_FALSE(a.add(image));
    // An ECG sample between the image and its transform (another device's time) cuts nothing.
    io::LiveMessage sample;
    sample.type = "SENSOR";
    sample.device = "ECG";
    sample.timestampSeconds = 1.0125;
    sample.content = io::LiveSensor{{-0.145}, 0};
    EXPECT_FALSE(a.add(sample));
    io::LiveMessage probe;
    probe.type = "TRANSFORM";
    probe.device = "ProbeToTracker";
    probe.timestampSeconds = 1.0;
    probe.content = io::LiveTransforms{{{"ProbeToTracker", dmat4(2.0)}}};
    EXPECT_FALSE(a.add(probe));
    const std::optional<io::RecordedFrame> f = a.flush(1e9);
    ASSERT_TRUE(f);
    ASSERT_EQ(f->transforms.size(), 2u);  // ImageToReference and ProbeToTracker, both OK
    EXPECT_TRUE(f->transforms[0].ok && f->transforms[1].ok);
    std::map<std::string, std::string> fields(f->fields.begin(), f->fields.end());
    EXPECT_EQ(fields.at("EcgSamples"), "1.012500 -0.145");
    EXPECT_EQ(fields.at("IgtlStatus1"), "Tracker 2 7 Not_Ready cable unplugged");
    EXPECT_EQ(fields.at("IgtlString1"), "Note start");

    // The widest numbers (a 32-bit second, a value with an exponent) still make lines PLUS reads
    // whole (fgets of 1000 characters): 60 samples in three lines.
    io::TrackedFrameAssembler wide;
    io::LiveMessage block = sample;
    block.timestampSeconds = 4294967295.5;
    block.content = io::LiveSensor{std::vector<double>(60, -1.23456789e-05), 0};
    image.timestampSeconds = 4294967295.5;
    wide.add(block);
    wide.add(image);
    const std::optional<io::RecordedFrame> w = wide.flush(1e9);
    ASSERT_TRUE(w);
    std::size_t samples = 0;
    for (const auto& [name, value] : w->fields) {
        EXPECT_LT(std::string("Seq_Frame99999_").size() + name.size() + 3 + value.size(), 1000u) << name;
        samples += io::tokens(value).size() / 2;
    }
    EXPECT_EQ(samples, 60u);
    EXPECT_EQ(w->fields.size(), 3u);  // EcgSamples, EcgSamples2, EcgSamples3
}

TEST(TrackedSequenceReader, ReadsARecordingsEcgFieldsInTimeOrderAndRefusesMalformedOnes) {
    fusion::TrackedSequence seq;
    io::parseTrackedFields({{"Seq_Frame0001_EcgSamples", "2.0 0.25 2.5 -0.5"},
                            {"Seq_Frame0000_EcgSamples", "1.0 0.125"},
                            {"Seq_Frame0000_EcgSamples2", "1.5 0.75"},
                            {"Seq_Frame0001_EcgRPeaks", "2.25"},
                            {"Seq_Frame0000_EcgRPeaks", "1.25"},
                            {"Seq_Frame0000_IgtlString1", "Note start"}},
                           2, "rec.igs.mha", seq);
    ASSERT_EQ(seq.ecg.size(), 4u);
    const double times[] = {1.0, 1.5, 2.0, 2.5}, values[] = {0.125, 0.75, 0.25, -0.5};
    for (int i = 0; i < 4; ++i) {
        EXPECT_DOUBLE_EQ(seq.ecg[i].seconds, times[i]);
        EXPECT_DOUBLE_EQ(seq.ecg[i].millivolts, values[i]);
    }
    EXPECT_EQ(seq.rPeakSeconds, (std::vector<double>{1.25, 2.25}));
    EXPECT_EQ(seq.frames[0].fields.at("IgtlString1"), "Note start");
    const auto refused = [](const std::string& key, const std::string& value) {
        fusion::TrackedSequence s;
        try {
            io::parseTrackedFields({{key, value}}, 1, "rec.igs.mha", s);
        } catch (const io::InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(refused("Seq_Frame0000_EcgSamples", "1.0 0.5 2.0").find("Seq_Frame0000_EcgSamples"), std::string::npos);
    EXPECT_NE(refused("Seq_Frame0000_EcgSamples", "1.0 nan").find("rec.igs.mha"), std::string::npos);
    EXPECT_NE(refused("Seq_Frame0000_EcgRPeaks", "soon"), "");
}

}  // namespace
}  // namespace phasecast
