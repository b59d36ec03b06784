// The viewer's live modality (issue 21): `phasecast replay` of a real PLUS sequence over loopback
// into `phasecast view` of a scene whose plane is "igtl://127.0.0.1:PORT/Image_Reference",
// scripted to wait until every frame has come and the newest is shown. With --record the
// recording equals the source frame for frame (pixels, transforms, timestamps); the capture
// shows the newest frame where its tracked pose puts it (the plane's outline projected through
// the scene's camera, computed here from the source file); the status says connected, the rate
// and the drops; and with the replayed ECG of MIT-BIH record 100 the MR's phase is the last
// frame's phase against the record's annotated R peaks.
#include "apps/ChildProcess.h"
#include "io/igtl/LiveTestSupport.h"
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "fusion/Camera.h"
#include "io/ecg/WfdbRecord.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "io/video/PngWriter.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>

namespace phasecast {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr const char* Sequence = "us-tracked-plus/SpinePhantomFreehand.igs.mha";
constexpr const char* Config = "us-tracked-plus/config/PlusDeviceSet_SpinePhantomFreehandReconstructionOnly.xml";
constexpr int Width = 320, Height = 240;

class LiveViewerTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
        dir = test::scratchDir(std::string("live-viewer-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    // A scene of one live plane, drawn whole (sector "all") and opaque over a blue background.
    fs::path writeScene(int port, const fusion::Camera& camera, const std::string& device) {
        const nlohmann::json scene = {
            {"format", "phasecast-scene"},
            {"version", 2},
            {"modalities", {{{"kind", "plane"}, {"source", "igtl://127.0.0.1:" + std::to_string(port) + "/" + device},
                             {"sector", "all"}, {"opacity", 1.0}}}},
            {"camera", {{"eye", {camera.eye.x, camera.eye.y, camera.eye.z}},
                        {"target", {camera.target.x, camera.target.y, camera.target.z}},
                        {"up", {camera.up.x, camera.up.y, camera.up.z}},
                        {"fovYDegrees", camera.fovYDegrees}}},
            {"render", {{"background", {0.0, 0.0, 1.0}}}},
            {"playback", {{"bpm", 75.0}}}};
        const fs::path file = dir / "live.json";
        std::ofstream(file) << scene.dump(2);
        return file;
    }
    // replay (a child, listening) and the viewer on it (waited for); the viewer's output.
    test::CommandResult replayIntoViewer(const fs::path& source, const std::string& replayOptions, const fusion::Camera& camera,
                                         const std::string& script, const std::string& viewOptions,
                                         const std::string& device = "Image_Reference") {
        const int port = test::freePort();
        replay = std::make_unique<test::ChildProcess>(std::string(PHASECAST_BINARY) + " replay '" + source.string() + "' --igtl-listen " +
                                                          std::to_string(port) + " --wait 30 " + replayOptions,
                                                      (dir / "replay.txt").string());
        EXPECT_TRUE(test::waitForText((dir / "replay.txt").string(), "waiting for a peer", 20s));
        return test::runPhasecast("view " + test::quoted(writeScene(port, camera, device).string()) + " --size " + std::to_string(Width) + "x" +
                                  std::to_string(Height) + " --no-annotations --overwrite --script " + test::quoted(script) + " " + viewOptions);
    }
    fs::path dir;
    std::unique_ptr<test::ChildProcess> replay;
};

void expectMatrixNear(const dmat4& got, const dmat4& want, const std::string& what) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            ASSERT_NEAR(got[c][r], want[c][r], 1e-5 * std::max(1.0, std::abs(want[c][r]))) << what << " row " << r << " column " << c;
}

// Looking straight at the frame from 110 mm in front of it, rows downwards as in the image.
fusion::Camera cameraFacing(const dmat4& referenceFromIndex, const ivec3& dims) {
    const dvec3 centre = dvec3(referenceFromIndex * dvec4(0.5 * (dims.x - 1), 0.5 * (dims.y - 1), 0.0, 1.0));
    const dvec3 across = glm::normalize(dvec3(referenceFromIndex[0])), down = glm::normalize(dvec3(referenceFromIndex[1]));
    fusion::Camera c;
    c.target = centre;
    c.eye = centre - 110.0 * glm::normalize(glm::cross(across, down));
    c.up = -down;
    c.fovYDegrees = 40.0;
    return c;
}

// The frame's outline (pixel edges) projected into the capture: pixel x right, y down.
std::vector<dvec2> projectedOutline(const fusion::Camera& camera, const dmat4& referenceFromIndex, const ivec3& dims) {
    const dmat4 clipFromWorld = camera.clipFromView(double(Width) / Height) * camera.viewFromWorld();
    std::vector<dvec2> out;
    for (const dvec2 corner : {dvec2(-0.5, -0.5), dvec2(dims.x - 0.5, -0.5), dvec2(dims.x - 0.5, dims.y - 0.5), dvec2(-0.5, dims.y - 0.5)}) {
        const dvec4 clip = clipFromWorld * referenceFromIndex * dvec4(corner, 0.0, 1.0);
        out.push_back({(clip.x / clip.w + 1.0) * 0.5 * Width, (1.0 - clip.y / clip.w) * 0.5 * Height});
    }
    return out;
}

TEST_F(LiveViewerTest, ReplayedFramesAreRecordedAndTheNewestIsDrawnAtItsTrackedPose) {
    PHASECAST_REQUIRE_DATA(Sequence);
    const fs::path source = test::dataDir() / Sequence, config = test::dataDir() / Config;
    io::TrackedSequenceOptions options;
    options.calibration = config.string();
    const fusion::TrackedSequence sent = io::readTrackedSequence(source, options);
    const std::size_t last = sent.frames.size() - 1;
    bool ok = false;
    const std::optional<dmat4> pose = sent.worldFromIndex(last, "Reference", &ok);
    ASSERT_TRUE(pose && ok);
    const ivec3 dims = sent.images.geometry.dims;
    const fusion::Camera camera = cameraFacing(*pose, dims);
    const fs::path recording = dir / "recorded.igs.mha", capture = dir / "capture.png";
    // Paced by the recorded timestamps (1.8 s): connected while it sends, then the peer closes.
    const test::CommandResult v = replayIntoViewer(source, "--calibration '" + config.string() + "'", camera,
                                                   "live-wait 1 60; live; live-wait " + std::to_string(sent.frames.size()) + " 60; wait 5; live",
                                                   "--capture '" + capture.string() + "' --record '" + recording.string() + "'");
    ASSERT_EQ(v.exitCode, 0) << v.output;
    ASSERT_TRUE(replay->wait(30s).finished);

    // The status lines: connected while frames come, with a rate and the drops; then the peer
    // gone (replay ends) and the newest frame shown, every frame either shown or counted dropped.
    const std::regex connected(R"(live: plane 0 igtl://\S+: connected, ([0-9.]+) fps shown, (\d+) shown, latency ([0-9.]+) ms.*, (\d+) dropped)");
    const std::regex closed(R"(live: plane 0 igtl://\S+: disconnected, reconnecting.*, ([0-9.]+) fps shown, (\d+) shown, latency ([0-9.]+) ms.*, (\d+) dropped .*frame t ([0-9.]+) s phase ([0-9.]+))");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(v.output, m, connected)) << v.output;
    EXPECT_GE(std::stoi(m[2]), 1);
    ASSERT_TRUE(std::regex_search(v.output, m, closed)) << v.output;
    EXPECT_GT(std::stod(m[1]), 0.0) << "a rate";
    EXPECT_GT(std::stod(m[3]), 0.0) << "a latency";
    EXPECT_EQ(std::stoul(m[2]) + std::stoul(m[4]), sent.frames.size()) << "shown + dropped = sent";
    EXPECT_NEAR(std::stod(m[5]), sent.frames[last].timestampSeconds, 1e-5) << "the newest frame is the one shown";

    // The recording equals the source, frame for frame.
    const fusion::TrackedSequence got = io::readTrackedSequence(recording);
    ASSERT_EQ(got.frames.size(), sent.frames.size()) << v.output;
    for (std::size_t f = 0; f < sent.frames.size(); ++f) {
        SCOPED_TRACE("frame " + std::to_string(f));
        ASSERT_TRUE(*got.images.frames[f] == *sent.images.frames[f]) << "pixels differ";
        EXPECT_NEAR(got.frames[f].timestampSeconds, sent.frames[f].timestampSeconds, 5e-8);
        for (const auto& [name, t] : sent.frames[f].transforms) {
            const auto it = got.frames[f].transforms.find(name);
            ASSERT_EQ(it != got.frames[f].transforms.end() && it->second.ok, t.ok) << name;
            if (t.ok) expectMatrixNear(it->second.toFromFrom, t.toFromFrom, name);
        }
        bool gotOk = false;
        const auto have = got.worldFromIndex(f, "Reference", &gotOk);
        bool sentOk = false;
        const auto want = sent.worldFromIndex(f, "Reference", &sentOk);
        ASSERT_TRUE(have && gotOk && want && sentOk);
        expectMatrixNear(*have, *want, "ImageToReference");
    }

    // The plane covers its projected outline and nothing else: the pose, not only some pixels.
    const fusion::RgbaImage picture = io::readPng(capture);
    ASSERT_EQ(picture.width, Width);
    const std::vector<dvec2> outline = projectedOutline(camera, *pose, dims);
    dvec2 lo(1e9), hi(-1e9);
    for (const dvec2& p : outline) lo = glm::min(lo, p), hi = glm::max(hi, p);
    ASSERT_GT(hi.x - lo.x, 0.3 * Width) << "the camera frames the plane";
    ivec2 planeLo(Width, Height), planeHi(-1);
    std::size_t planePixels = 0;
    for (int y = 0; y < Height; ++y)
        for (int x = 0; x < Width; ++x) {
            const std::uint8_t* px = &picture.pixels[(std::size_t(y) * Width + x) * 4];
            if (int(px[0]) <= int(px[2]) - 128) continue;  // the blue background
            ++planePixels;
            planeLo = glm::min(planeLo, ivec2(x, y)), planeHi = glm::max(planeHi, ivec2(x, y));
        }
    ASSERT_GT(planePixels, 0u) << "no plane in the capture";
    EXPECT_NEAR(planeLo.x, lo.x, 2.0);
    EXPECT_NEAR(planeLo.y, lo.y, 2.0);
    EXPECT_NEAR(planeHi.x + 1, hi.x, 2.0);
    EXPECT_NEAR(planeHi.y + 1, hi.y, 2.0);
    double area = 0.0;  // shoelace
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const dvec2 a = outline[i], b = outline[(i + 1) % outline.size()];
        area += 0.5 * (a.x * b.y - b.x * a.y);
    }
    EXPECT_NEAR(double(planePixels), std::abs(area), 0.03 * std::abs(area));

    // And the right way up: the frame's 8x8 block means against the capture's gray where each
    // block's centre projects (a frame flipped top to bottom fills the same outline). The frame is
    // nearly symmetric left to right at this scale, so a mirror is told by the outline alone (the
    // calibrated pose shears it: a mirrored pose would not fill the same one).
    const dmat4 clipFromWorld = camera.clipFromView(double(Width) / Height) * camera.viewFromWorld();
    const std::vector<std::byte>& pixels = *sent.images.frames[last];
    std::vector<double> blocks, shown;
    for (int by = 0; by < 8; ++by)
        for (int bx = 0; bx < 8; ++bx) {
            const int x0 = bx * dims.x / 8, x1 = (bx + 1) * dims.x / 8, y0 = by * dims.y / 8, y1 = (by + 1) * dims.y / 8;
            double sum = 0.0;
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) sum += double(std::uint8_t(pixels[std::size_t(y) * dims.x + x]));
            blocks.push_back(sum / double((x1 - x0) * (y1 - y0)));
            const dvec4 clip = clipFromWorld * *pose * dvec4(0.5 * (x0 + x1 - 1), 0.5 * (y0 + y1 - 1), 0.0, 1.0);
            const ivec2 at((clip.x / clip.w + 1.0) * 0.5 * Width, (1.0 - clip.y / clip.w) * 0.5 * Height);
            double g = 0.0;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) g += picture.pixels[(std::size_t(at.y + dy) * Width + (at.x + dx)) * 4];
            shown.push_back(g / 25.0);
        }
    const auto correlation = [](const std::vector<double>& a, const std::vector<double>& b) {
        double ma = 0, mb = 0, ab = 0, aa = 0, bb = 0;
        for (std::size_t i = 0; i < a.size(); ++i) ma += a[i] / a.size(), mb += b[i] / b.size();
        for (std::size_t i = 0; i < a.size(); ++i) ab += (a[i] - ma) * (b[i] - mb), aa += (a[i] - ma) * (a[i] - ma), bb += (b[i] - mb) * (b[i] - mb);
        return ab / std::sqrt(aa * bb);
    };
    std::vector<double> flipped(blocks.size());
    for (int i = 0; i < 64; ++i) flipped[i] = blocks[(7 - i / 8) * 8 + i % 8];
    EXPECT_GT(correlation(blocks, shown), 0.9);
    EXPECT_LT(correlation(flipped, shown), 0.5) << "the test tells a flipped frame";
}

// The replayed ECG (MIT-BIH 100, from the first frame's timestamp on) sets the phase: the MR is
// shown at the newest frame's phase against the record's annotated beats, predicted over the
// median of the recent RR intervals as the clock predicts it (the detector finds each R peak
// within a few ms: io tests QrsRecord100.*).
TEST_F(LiveViewerTest, ThePhaseOfTheNewestFrameFollowsTheReplayedEcg) {
    constexpr const char* Nwire = "us-tracked-plus/NwirePhantomFreehand.igs.mha";
    PHASECAST_REQUIRE_DATA(Nwire);
    PHASECAST_REQUIRE_DATA("ecg-mitbih/100.hea");
    const fs::path blocks = test::dataDir() / Nwire, ecg = test::dataDir() / "ecg-mitbih/100.hea";
    const fusion::TrackedSequence sent = io::readTrackedSequence(blocks);
    const double start = sent.frames.front().timestampSeconds, newest = sent.frames.back().timestampSeconds;
    fusion::Camera camera;  // the frames go unposed (no calibration): any view
    const test::CommandResult v = replayIntoViewer(blocks, "--rate 0 --ecg '" + ecg.string() + "'", camera,
                                                   "live-wait " + std::to_string(sent.frames.size()) + " 60; wait 5; live",
                                                   "--capture '" + (dir / "c.png").string() + "' --record '" + (dir / "rec.igs.mha").string() + "'",
                                                   "Image");  // unposed: replay sends them as device "Image"
    ASSERT_EQ(v.exitCode, 0) << v.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(v.output, m, std::regex(R"(frame t ([0-9.]+) s phase ([0-9.]+), ECG (\d+) R peaks)"))) << v.output;
    ASSERT_NEAR(std::stod(m[1]), newest, 1e-5);
    const double phase = std::stod(m[2]);

    const io::EcgRecord record = io::readWfdbRecord(ecg);
    std::vector<double> beats;  // live time: the ECG starts at the first frame's timestamp
    for (const io::EcgAnnotation& a : io::readWfdbAnnotations(test::dataDir() / "ecg-mitbih/100.atr", record.sampleRateHz))
        if (a.isBeat && start + a.seconds <= newest) beats.push_back(start + a.seconds);
    ASSERT_GE(beats.size(), 8u);
    EXPECT_GE(std::stoi(m[3]), int(beats.size()) - 3) << "the detector found the beats (its first 2 s are learning)";
    std::vector<double> rr;
    for (std::size_t i = beats.size() - std::min<std::size_t>(beats.size(), 9) + 1; i < beats.size(); ++i) rr.push_back(beats[i] - beats[i - 1]);
    std::sort(rr.begin(), rr.end());
    const double predicted = rr[rr.size() / 2];
    const double want = std::fmod((newest - beats.back()) / predicted, 1.0);
    const double error = std::abs(phase - want);
    EXPECT_LT(std::min(error, 1.0 - error), 0.05) << "phase " << phase << ", annotated " << want << "\n" << v.output;
    // `view --record` kept the ECG too: every sample at its own time with its value, and the R
    // peaks detected in it, each an annotated beat.
    const fusion::TrackedSequence rec = io::readTrackedSequence(dir / "rec.igs.mha");
    ASSERT_GT(rec.ecg.size(), 360u * 8u);
    for (std::size_t i = 0; i < rec.ecg.size(); ++i) {
        ASSERT_NEAR(rec.ecg[i].seconds, start + double(i) / record.sampleRateHz, 2e-6) << "sample " << i;
        ASSERT_NEAR(rec.ecg[i].millivolts, record.millivolts[0][i], 1e-5) << "sample " << i;
    }
    EXPECT_GE(rec.rPeakSeconds.size(), beats.size() - 3);
    for (double p : rec.rPeakSeconds)
        EXPECT_TRUE(std::any_of(beats.begin(), beats.end(), [&](double b) { return std::abs(b - p) <= 0.020; })) << "R peak at " << p;
    // Not the phase the set heart rate (75 bpm) would give from timestamp 0.
    const double byRate = std::fmod(newest * 75.0 / 60.0, 1.0);
    EXPECT_GT(std::min(std::abs(byRate - want), 1.0 - std::abs(byRate - want)), 0.1) << "the test tells the ECG from the set rate";
}

// The Modalities panel's disconnect and connect (the script's live-connect): disconnected, the
// last frame stays and nothing more is taken; connected again, frames come on.
TEST_F(LiveViewerTest, DisconnectAndConnectAgain) {
    PHASECAST_REQUIRE_DATA(Sequence);
    const fs::path source = test::dataDir() / Sequence, config = test::dataDir() / Config;
    fusion::Camera camera;
    const test::CommandResult v = replayIntoViewer(source, "--loop --calibration '" + config.string() + "'", camera,
                                                   "live-wait 3 60; live-connect off; wait 3; live; live-connect on; live-wait 3 60; live; quit", "");
    ASSERT_EQ(v.exitCode, 0) << v.output;
    std::smatch off, on;
    ASSERT_TRUE(std::regex_search(v.output, off, std::regex(R"(live: plane 0 \S+: disconnected \(by you\), [0-9.]+ fps shown, (\d+) shown)"))) << v.output;
    const std::string after = off.suffix();
    ASSERT_TRUE(std::regex_search(after, on, std::regex(R"(live: plane 0 \S+: connected, [0-9.]+ fps shown, (\d+) shown)"))) << v.output;
    EXPECT_GE(std::stoi(off[1]), 1);
    EXPECT_GT(std::stoi(on[1]), std::stoi(off[1])) << "frames came again";
}

}  // namespace
}  // namespace phasecast
