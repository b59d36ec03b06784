// OpenIGTLink messages through phasecast's sender and receiver on loopback: every type decodes
// to what was packed (pixels byte for byte, matrices to float precision, timestamps to the
// nanosecond), images posed with PLUS's centre convention, and the bounded ring drops the oldest.
#include "LiveTestSupport.h"

#include "io/InputError.h"
#include "io/igtl/IgtlAddress.h"
#include "io/igtl/IgtlSend.h"

#include <igtlQuaternionTrackingDataMessage.h>
#include <igtlTrackingDataMessage.h>

#include <cmath>
#include <cstring>
#include <type_traits>
#include <limits>
#include <numeric>

namespace phasecast {
namespace {

using namespace std::chrono_literals;

dmat4 pose(double degreesAboutZ, dvec3 t, dvec3 spacing) {
    const double a = glm::radians(degreesAboutZ);
    dmat4 m(1.0);
    m[0] = dvec4(std::cos(a) * spacing.x, std::sin(a) * spacing.x, 0, 0);
    m[1] = dvec4(-std::sin(a) * spacing.y, std::cos(a) * spacing.y, 0, 0);
    m[2] = dvec4(0, 0, spacing.z, 0);
    m[3] = dvec4(t, 1);
    return m;
}

void expectNear(const dmat4& a, const dmat4& b, double tolerance) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "element row " << r << " column " << c;
}

template <typename T>
io::LiveImage ramp(ivec3 dims, fusion::ScalarType type, dmat4 frameFromIndex) {
    io::LiveImage image;
    image.scalarType = type;
    image.dims = dims;
    image.frameFromIndex = frameFromIndex;
    std::vector<T> values(std::size_t(dims.x) * dims.y * dims.z);
    // Integer types wrap within their range (a float outside it converted to T would be undefined).
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double v = double(i % 4093) * 0.75 + 1.0;
        if constexpr (std::is_integral_v<T>)
            values[i] = T(static_cast<long long>(v) % (static_cast<long long>(std::numeric_limits<T>::max()) + 1));
        else
            values[i] = T(v);
    }
    auto bytes = std::make_shared<std::vector<std::byte>>(values.size() * sizeof(T));
    std::memcpy(bytes->data(), values.data(), bytes->size());
    image.pixels = bytes;
    return image;
}

TEST(IgtlImagePose, CentreConventionOfPlusForFramesAndOfSlicerForVolumes) {
    // A 2D frame: the matrix's translation is the point of pixel (w/2, h/2, 0), as PLUS packs it.
    const dmat4 frame = pose(30.0, {10, -20, 5}, {0.08, 0.09, 1.0});
    dmat4 m;
    dvec3 s;
    io::messageMatrixOf(frame, {820, 616, 1}, m, s);
    EXPECT_NEAR(s.x, 0.08, 1e-12);
    EXPECT_NEAR(s.y, 0.09, 1e-12);
    const dvec4 centre = frame * dvec4(410.0, 308.0, 0.0, 1.0);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(m[3][a], centre[a], 1e-9);
    EXPECT_NEAR(glm::length(dvec3(m[0])), 1.0, 1e-12);
    expectNear(io::frameFromIndexOf(m, s, {820, 616, 1}), frame, 1e-9);
    // A volume: the centre of its voxel grid, ((d - 1) / 2).
    const dmat4 volume = pose(-45.0, {1, 2, 3}, {0.5, 0.5, 0.7});
    io::messageMatrixOf(volume, {128, 128, 64}, m, s);
    const dvec4 middle = volume * dvec4(63.5, 63.5, 31.5, 1.0);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(m[3][a], middle[a], 1e-9);
    expectNear(io::frameFromIndexOf(m, s, {128, 128, 64}), volume, 1e-9);
}

TEST(IgtlLoopback, ImagesOfEachTypeArriveWithEqualPixelsPoseAndTime) {
    test::LoopbackPair link;
    ASSERT_EQ(link.sender->peerCount(), 1u);
    const std::vector<io::LiveImage> sent = {
        ramp<std::uint8_t>({820, 616, 1}, fusion::ScalarType::UInt8, pose(20.0, {5, 6, 7}, {0.08, 0.08, 1.0})),
        ramp<std::uint16_t>({16, 12, 8}, fusion::ScalarType::UInt16, pose(-10.0, {-3, 0, 9}, {0.5, 0.6, 0.7})),
        ramp<float>({9, 7, 5}, fusion::ScalarType::Float32, pose(90.0, {100, 200, -50}, {1.0, 1.0, 2.0})),
    };
    const double times[] = {215.102186, 215.135519, 4000000.000000001};
    for (std::size_t i = 0; i < sent.size(); ++i) link.sender->send(io::packImage("Image_Reference", times[i], sent[i]));
    const auto got = test::takeMessages(*link.ring, sent.size(), 5s);
    ASSERT_EQ(got.size(), sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(got[i].type, "IMAGE");
        EXPECT_EQ(got[i].device, "Image_Reference");
        // The header's 32-bit fraction of a second, as the library converts it: to about 20 ns.
        EXPECT_NEAR(got[i].timestampSeconds, times[i], 5e-8);
        const auto& image = std::get<io::LiveImage>(got[i].content);
        EXPECT_EQ(image.scalarType, sent[i].scalarType);
        EXPECT_EQ(image.dims, sent[i].dims);
        ASSERT_TRUE(image.pixels);
        EXPECT_TRUE(*image.pixels == *sent[i].pixels);
        // The message carries float32: the pose comes back to float precision.
        expectNear(image.frameFromIndex, sent[i].frameFromIndex, 1e-4);
    }
}

TEST(IgtlLoopback, TransformsTrackingDataSensorStatusAndStringArrive) {
    test::LoopbackPair link;
    ASSERT_EQ(link.sender->peerCount(), 1u);
    const dmat4 probe = pose(33.0, {172.641, -98.0022, -22.0262}, {1, 1, 1});
    link.sender->send(io::packTransform("ProbeToTracker", 1.5, probe));
    const std::vector<double> ecg = {0.125, -0.5, 1.75, 3.0e-3};
    link.sender->send(io::packSensor("ECG", 2.25, ecg));
    link.sender->send(io::packStatus("Status", 3.0, {1, 7, "OK", "all good"}));
    link.sender->send(io::packString("Text", 4.0, "hello PLUS"));
    // TDATA and QTDATA, packed with the library as a tracker would.
    igtl::TrackingDataMessage::Pointer tdata = igtl::TrackingDataMessage::New();
    for (const char* name : {"StylusToTracker", "ProbeToTracker"}) {
        igtl::TrackingDataElement::Pointer e = igtl::TrackingDataElement::New();
        e->SetName(name);
        igtl::Matrix4x4 m;
        igtl::IdentityMatrix(m);
        m[0][3] = 11.0f;
        m[1][3] = name[0] == 'S' ? 22.0f : 33.0f;
        e->SetMatrix(m);
        tdata->AddTrackingDataElement(e);
    }
    tdata->SetDeviceName("Tracker");
    tdata->Pack();
    const auto* tp = static_cast<const unsigned char*>(tdata->GetPackPointer());
    link.sender->send({std::vector<unsigned char>(tp, tp + tdata->GetPackSize())});
    igtl::QuaternionTrackingDataMessage::Pointer qtdata = igtl::QuaternionTrackingDataMessage::New();
    igtl::QuaternionTrackingDataElement::Pointer q = igtl::QuaternionTrackingDataElement::New();
    q->SetName("NeedleToTracker");
    q->SetPosition(1.0f, 2.0f, 3.0f);
    q->SetQuaternion(0.0f, 0.0f, std::sin(0.25f), std::cos(0.25f));  // 0.5 rad about z
    qtdata->AddQuaternionTrackingDataElement(q);
    qtdata->SetDeviceName("Tracker");
    qtdata->Pack();
    const auto* qp = static_cast<const unsigned char*>(qtdata->GetPackPointer());
    link.sender->send({std::vector<unsigned char>(qp, qp + qtdata->GetPackSize())});

    const auto got = test::takeMessages(*link.ring, 6, 5s);
    ASSERT_EQ(got.size(), 6u);
    const auto& t = std::get<io::LiveTransforms>(got[0].content).transforms;
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].name, "ProbeToTracker");
    expectNear(t[0].toFromFrom, probe, 3e-5);  // float32 on the wire
    EXPECT_NEAR(got[0].timestampSeconds, 1.5, 5e-8);
    EXPECT_EQ(std::get<io::LiveSensor>(got[1].content).values, ecg);  // float64 on the wire: exact
    const auto& status = std::get<io::LiveStatus>(got[2].content);
    EXPECT_EQ(status.code, 1);
    EXPECT_EQ(status.subCode, 7);
    EXPECT_EQ(status.text, "all good");
    EXPECT_EQ(std::get<io::LiveText>(got[3].content).text, "hello PLUS");
    const auto& tracked = std::get<io::LiveTransforms>(got[4].content).transforms;
    ASSERT_EQ(tracked.size(), 2u);
    EXPECT_EQ(tracked[0].name, "StylusToTracker");
    EXPECT_DOUBLE_EQ(tracked[0].toFromFrom[3][1], 22.0);
    EXPECT_EQ(tracked[1].name, "ProbeToTracker");
    EXPECT_DOUBLE_EQ(tracked[1].toFromFrom[3][1], 33.0);
    const auto& needle = std::get<io::LiveTransforms>(got[5].content).transforms;
    ASSERT_EQ(needle.size(), 1u);
    EXPECT_EQ(needle[0].name, "NeedleToTracker");
    EXPECT_NEAR(needle[0].toFromFrom[0][0], std::cos(0.5), 1e-6);
    EXPECT_NEAR(needle[0].toFromFrom[0][1], std::sin(0.5), 1e-6);
    EXPECT_NEAR(needle[0].toFromFrom[3][2], 3.0, 1e-6);
    EXPECT_EQ(link.receiver->status().transforms, 4u);
}

TEST(LiveRing, DropsTheOldestAndCountsIt) {
    fusion::LiveRing<int> ring(3);
    for (int i = 0; i < 5; ++i) ring.push(i);
    EXPECT_EQ(ring.dropped(), 2u);
    EXPECT_EQ(ring.takeAll(), (std::vector<int>{2, 3, 4}));
    for (int i = 0; i < 3; ++i) ring.push(10 + i);
    EXPECT_EQ(ring.takeNewest(), 12);
    EXPECT_EQ(ring.dropped(), 4u);  // the display's take drops what it skips
    EXPECT_EQ(ring.size(), 0u);
}

TEST(IgtlAddress, ParsesHostPortAndDeviceAndNamesWhatIsWrong) {
    const io::IgtlAddress a = io::parseIgtlAddress("igtl://127.0.0.1:18945/Image_Reference", "scene.json", "/planes/0/source");
    EXPECT_EQ(a.host, "127.0.0.1");
    EXPECT_EQ(a.port, 18945);
    EXPECT_EQ(a.device, "Image_Reference");
    EXPECT_EQ(io::parseIgtlAddress("igtl://plus-server", "s", "f").port, 18944);
    try {
        io::parseIgtlAddress("igtl://host:99999/X", "scene.json", "/planes/0/source");
        FAIL() << "a port out of range was accepted";
    } catch (const io::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/planes/0/source"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("port"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace phasecast
