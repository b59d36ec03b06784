// Real peers: the OpenIGTLink example programs of Debian's openigtlink-examples, built from
// their sources. ImagerServer and TrackerServer send to phasecast's receiver (every image with
// the pixels of its raw file and the matrix and spacing it set; every transform the matrix
// the tracker computed); ReceiveClient receives from `phasecast replay` (every frame and every
// valid transform of a real PLUS sequence, CRC-checked by the library, with equal matrices).
#include "LiveTestSupport.h"

#include "apps/ChildProcess.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "support/TestData.h"

#include <igtlMath.h>

#include <cmath>
#include <math.h>
#include <regex>
#include <sstream>

namespace phasecast {
namespace {

using namespace std::chrono_literals;

std::vector<unsigned char> fileBytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

#ifdef IGTL_EXAMPLE_ImagerServer
TEST(IgtlPeers, ImagerServerImagesArriveWithTheirPixelsAndMatrixAndAfterItsReconnect) {
    const int port = test::freePort();
    test::ChildProcess server(std::string(IGTL_EXAMPLE_ImagerServer) + " " + std::to_string(port) + " 200 " + IGTL_EXAMPLE_IMAGES,
                              test::scratchDir("imager") / "server.txt");
    io::IgtlReceiverOptions options;
    options.backoffMin = 20ms;
    auto receiver = io::IgtlReceiver::connect("127.0.0.1", port, options);
    auto ring = receiver->subscribe(256);
    // 100 images a connection; then ImagerServer drops it and phasecast connects again.
    const auto got = test::takeMessages(*ring, 105, 10s);
    ASSERT_EQ(got.size(), 105u) << io::describeLiveStatus(receiver->status());
    EXPECT_GE(receiver->status().connections, 2u);
    std::vector<std::vector<unsigned char>> raw;
    for (int i = 1; i <= 5; ++i) raw.push_back(fileBytes(std::filesystem::path(IGTL_EXAMPLE_IMAGES) / ("igtlTestImage" + std::to_string(i) + ".raw")));
    for (std::size_t k = 0; k < got.size(); ++k) {
        SCOPED_TRACE(k);
        ASSERT_EQ(got[k].type, "IMAGE");
        EXPECT_EQ(got[k].device, "ImagerClient");
        const auto& image = std::get<io::LiveImage>(got[k].content);
        EXPECT_EQ(image.dims, ivec3(256, 256, 1));
        EXPECT_EQ(image.spacing, dvec3(1.0, 1.0, 5.0));
        // Its fixed matrix: x, -y, z, no translation.
        dmat4 expected(1.0);
        expected[1][1] = -1.0;
        EXPECT_EQ(image.messageMatrix, expected);
        const auto& pixels = raw[(k % 100) % 5];
        ASSERT_EQ(image.pixels->size(), pixels.size());
        EXPECT_EQ(std::memcmp(image.pixels->data(), pixels.data(), pixels.size()), 0);
    }
}
#endif

#ifdef IGTL_EXAMPLE_TrackerServer
// TrackerServer's GetRandomTestMatrix, step by step with the same types.
struct TrackerMatrix {
    igtl::Matrix4x4 m;
};
std::vector<TrackerMatrix> trackerMatrices(int count) {
    std::vector<TrackerMatrix> all(static_cast<std::size_t>(count));
    float phi = 0.0, theta = 0.0;
    for (int k = 0; k < count; ++k) {
        float position[3], orientation[4];
        position[0] = 50.0 * cos(phi);
        position[1] = 50.0 * sin(phi);
        position[2] = 50.0 * cos(phi);
        phi = phi + 0.2;
        orientation[0] = 0.0;
        orientation[1] = 0.6666666666 * cos(theta);
        orientation[2] = 0.577350269189626;
        orientation[3] = 0.6666666666 * sin(theta);
        theta = theta + 0.1;
        igtl::QuaternionToMatrix(orientation, all[std::size_t(k)].m);
        for (int r = 0; r < 3; ++r) all[std::size_t(k)].m[r][3] = position[r];
    }
    return all;
}

TEST(IgtlPeers, TrackerServerTransformsArriveAsTheTrackerComputedThem) {
    const int port = test::freePort();
    test::ChildProcess server(std::string(IGTL_EXAMPLE_TrackerServer) + " " + std::to_string(port) + " 200",
                              test::scratchDir("tracker") / "server.txt");
    io::IgtlReceiverOptions options;
    options.backoffMin = 20ms;
    auto receiver = io::IgtlReceiver::connect("127.0.0.1", port, options);
    auto ring = receiver->subscribe(256);
    const auto got = test::takeMessages(*ring, 100, 10s);
    ASSERT_EQ(got.size(), 100u) << io::describeLiveStatus(receiver->status());
    const std::vector<TrackerMatrix> expected = trackerMatrices(100);
    for (std::size_t k = 0; k < got.size(); ++k) {
        SCOPED_TRACE(k);
        ASSERT_EQ(got[k].type, "TRANSFORM");
        const auto& t = std::get<io::LiveTransforms>(got[k].content).transforms;
        ASSERT_EQ(t.size(), 1u);
        EXPECT_EQ(t[0].name, "Tracker");
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(float(t[0].toFromFrom[c][r]), expected[k].m[r][c]) << r << "," << c;
    }
}
#endif

#ifdef IGTL_EXAMPLE_ReceiveClient
// The matrices ReceiveClient printed after each "Receiving TRANSFORM data type." (PrintMatrix:
// four rows of four numbers).
std::vector<std::array<double, 16>> printedTransforms(const std::string& output) {
    std::vector<std::array<double, 16>> out;
    std::istringstream in(output);
    std::string line;
    const std::regex number(R"([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)");
    while (std::getline(in, line)) {
        if (line.find("Receiving TRANSFORM data type.") == std::string::npos) continue;
        std::array<double, 16> m{};
        int n = 0;
        while (n < 16 && std::getline(in, line))
            for (auto it = std::sregex_iterator(line.begin(), line.end(), number); it != std::sregex_iterator() && n < 16; ++it)
                m[std::size_t(n++)] = std::stod(it->str());
        out.push_back(m);
    }
    return out;
}

std::size_t countOf(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

TEST(IgtlPeers, ReceiveClientGetsEveryFrameAndTransformOfAReplayedPlusSequence) {
    PHASECAST_REQUIRE_DATA("us-tracked-plus/SpinePhantomFreehand.igs.mha");
    const auto source = test::dataDir() / "us-tracked-plus/SpinePhantomFreehand.igs.mha";
    const auto config = test::dataDir() / "us-tracked-plus/config/PlusDeviceSet_SpinePhantomFreehandReconstructionOnly.xml";
    const auto dir = test::scratchDir("receiveclient");
    const int port = test::freePort();
    test::ChildProcess replay(std::string(PHASECAST_BINARY) + " replay '" + source.string() + "' --igtl-listen " + std::to_string(port) +
                                  " --rate 100 --calibration '" + config.string() + "' --wait 20",
                              (dir / "replay.txt").string());
    ASSERT_TRUE(test::waitForText((dir / "replay.txt").string(), "waiting for a peer", 20s));
    test::ChildProcess client(std::string(IGTL_EXAMPLE_ReceiveClient) + " 127.0.0.1 " + std::to_string(port), (dir / "client.txt").string());
    const test::ChildResult c = client.wait(20s);
    const test::ChildResult r = replay.wait(20s);
    ASSERT_TRUE(c.finished && r.finished) << r.output;
    ASSERT_EQ(r.exitCode, 0) << r.output;
    io::TrackedSequenceOptions options;
    options.calibration = config;
    const fusion::TrackedSequence seq = io::readTrackedSequence(source, options);
    // Every image, its header CRC-checked (ReceiveClient prints the device only then).
    EXPECT_EQ(countOf(c.output, "Receiving IMAGE data type."), seq.frames.size());
    EXPECT_EQ(countOf(c.output, "Device Name           : Image_Reference"), seq.okFrameCount("Reference"));
    EXPECT_EQ(countOf(c.output, "Dimensions            : (820, 616, 1)"), seq.frames.size());
    // Every valid transform, in order, with its matrix (printed to the digits PrintMatrix shows).
    std::vector<dmat4> sent;
    for (const auto& f : seq.frames)
        for (const auto& [name, t] : f.transforms)
            if (t.ok) sent.push_back(t.toFromFrom);
    const auto printed = printedTransforms(c.output);
    ASSERT_EQ(printed.size(), sent.size());
    for (std::size_t k = 0; k < sent.size(); ++k)
        for (int r = 0; r < 4; ++r)
            for (int col = 0; col < 4; ++col) {
                const double want = sent[k][col][r];
                ASSERT_NEAR(printed[k][std::size_t(r * 4 + col)], want, 1e-5 * std::max(1.0, std::abs(want))) << "transform " << k;
            }
}
#endif

}  // namespace
}  // namespace phasecast
