// A hostile peer: garbage, an oversized header, a bad CRC, an image whose header claims more
// pixels than its body holds, a type phasecast does not take, a stall and a cut inside a message, and a flood faster than the
// consumer takes. The receiver counts each, drops and reconnects where the stream is lost, keeps
// every valid image that came between the faults, and its memory stays flat.
#include "LiveTestSupport.h"

#include "io/igtl/IgtlSend.h"
#include "support/HostMemory.h"

#include <igtlPointMessage.h>
#include <igtl_header.h>
#include <igtl_util.h>

#include <atomic>
#include <cstring>
#include <fstream>

#include <arpa/inet.h>

namespace phasecast {
namespace {

using namespace std::chrono_literals;

// A plain TCP server the test drives connection by connection.
class RawServer {
public:
    RawServer() {
        fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        const int yes = 1;
        ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
        ::listen(fd_, 4);
        socklen_t len = sizeof a;
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
        port_ = ntohs(a.sin_port);
    }
    ~RawServer() { ::close(fd_); }
    int port() const { return port_; }
    int accept() { return ::accept(fd_, nullptr, nullptr); }

private:
    int fd_ = -1, port_ = 0;
};

void sendAll(int fd, const void* data, std::size_t bytes) {
    const auto* p = static_cast<const char*>(data);
    while (bytes > 0) {
        const ssize_t n = ::send(fd, p, bytes, MSG_NOSIGNAL);
        if (n <= 0) return;
        p += n;
        bytes -= std::size_t(n);
    }
}
void sendAll(int fd, const io::IgtlPacked& m) { sendAll(fd, m.bytes.data(), m.bytes.size()); }

io::IgtlPacked validImage(std::uint8_t fill, ivec3 dims = {32, 24, 1}) {
    io::LiveImage image;
    image.dims = dims;
    image.pixels = std::make_shared<std::vector<std::byte>>(std::size_t(dims.x) * dims.y * dims.z, std::byte(fill));
    return io::packImage("Image_Reference", 1.0 + fill, image);
}

// Rewrites the header's CRC for a body changed on purpose, with the library's own crc64.
void fixCrc(io::IgtlPacked& m) {
    igtl_header h;
    std::memcpy(&h, m.bytes.data(), IGTL_HEADER_SIZE);
    igtl_header_convert_byte_order(&h);
    h.crc = crc64(m.bytes.data() + IGTL_HEADER_SIZE, h.body_size, 0);
    igtl_header_convert_byte_order(&h);
    std::memcpy(m.bytes.data(), &h, IGTL_HEADER_SIZE);
}

TEST(IgtlFaults, EveryFaultIsCountedTheValidImagesKeptAndItReconnects) {
    ::signal(SIGPIPE, SIG_IGN);
    RawServer server;
    io::IgtlReceiverOptions options;
    options.stallLimit = 300ms;
    options.backoffMin = 20ms;
    options.backoffMax = 100ms;
    auto receiver = io::IgtlReceiver::connect("127.0.0.1", server.port(), options);
    auto ring = receiver->subscribe(8);
    const std::size_t heapBefore = test::liveHeapBytes(), residentBefore = test::residentBytes();

    // 1: garbage.
    int c = server.accept();
    std::vector<unsigned char> garbage(300);
    for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<unsigned char>(i * 37 + 11);
    sendAll(c, garbage.data(), garbage.size());
    ::close(c);
    // 2: a well-formed header claiming a 4 GiB body: refused before any allocation.
    c = server.accept();
    io::IgtlPacked huge = validImage(1);
    igtl_header h;
    std::memcpy(&h, huge.bytes.data(), IGTL_HEADER_SIZE);
    igtl_header_convert_byte_order(&h);
    h.body_size = 4ull << 30;
    igtl_header_convert_byte_order(&h);
    std::memcpy(huge.bytes.data(), &h, IGTL_HEADER_SIZE);
    sendAll(c, huge);
    ::close(c);
    // 3: a bad CRC and a lying image header (both skipped, the connection kept), a valid image,
    // then half a message and a stall past the limit.
    c = server.accept();
    io::IgtlPacked badCrc = validImage(2);
    badCrc.bytes.back() ^= 0x5a;
    sendAll(c, badCrc);
    io::IgtlPacked lying = validImage(3);
    // igtl_image_header.size[0] and subvol_size[0] (big-endian): 4128 columns in a 32x24 body.
    for (std::size_t field : {6, 66}) lying.bytes[IGTL_HEADER_SIZE + field] = 0x10;
    fixCrc(lying);
    sendAll(c, lying);
    // A type phasecast does not take (POINT): skipped whole, the stream goes on.
    igtl::PointMessage::Pointer point = igtl::PointMessage::New();
    igtl::PointElement::Pointer element = igtl::PointElement::New();
    element->SetName("Target");
    element->SetPosition(1.0f, 2.0f, 3.0f);
    point->AddPointElement(element);
    point->SetDeviceName("Planner");
    point->Pack();
    sendAll(c, point->GetPackPointer(), std::size_t(point->GetPackSize()));
    sendAll(c, validImage(4));
    const io::IgtlPacked stalled = validImage(5);
    sendAll(c, stalled.bytes.data(), stalled.bytes.size() / 2);
    std::this_thread::sleep_for(600ms);
    ::close(c);
    // 4: a message cut by the peer leaving.
    c = server.accept();
    const io::IgtlPacked cut = validImage(6);
    sendAll(c, cut.bytes.data(), IGTL_HEADER_SIZE + 10);
    ::close(c);
    // 5: a flood of 820x616 frames while nobody takes them, then three that are kept.
    c = server.accept();
    const io::IgtlPacked big = validImage(7, {820, 616, 1});
    for (int i = 0; i < 200; ++i) sendAll(c, big);
    for (std::uint8_t fill : {8, 9, 10}) sendAll(c, validImage(fill));
    std::this_thread::sleep_for(300ms);
    ::close(c);

    const auto until = std::chrono::steady_clock::now() + 5s;
    while (receiver->status().connected && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(10ms);
    const io::LiveStreamStatus s = receiver->status();
    EXPECT_GE(s.connections, 5u);  // and perhaps one more, to the closing listener
    EXPECT_LE(s.connections, 6u);
    EXPECT_EQ(s.problems[int(io::IgtlProblem::Garbage)], 1u);
    EXPECT_EQ(s.problems[int(io::IgtlProblem::Oversized)], 1u);
    EXPECT_EQ(s.problems[int(io::IgtlProblem::BadCrc)], 1u);
    EXPECT_EQ(s.problems[int(io::IgtlProblem::Malformed)], 1u);
    EXPECT_EQ(s.problems[int(io::IgtlProblem::Truncated)], 2u);  // the stall and the cut
    EXPECT_EQ(s.problems[int(io::IgtlProblem::Ignored)], 1u);
    EXPECT_EQ(s.images, 1u + 200u + 3u);
    // The ring kept the newest 8 and counted the rest; the last three are the last sent.
    const auto kept = ring->takeAll();
    ASSERT_EQ(kept.size(), 8u);
    EXPECT_EQ(s.dropped, 204u - 8u);
    for (int k = 0; k < 3; ++k) {
        const auto& image = std::get<io::LiveImage>(kept[5 + k].content);
        EXPECT_EQ((*image.pixels)[0], std::byte(8 + k));
    }
    // 100 MB went through; the ring holds at most 8 frames (4 MB). Under ASan the resident size
    // also holds the quarantine of freed blocks: there the live heap is what stays flat.
    ring.reset();
    EXPECT_LT(double(test::liveHeapBytes()) - double(heapBefore), 48.0 * 1048576.0) << "the live heap grew";
    if (!test::AddressSanitized)
        EXPECT_LT(double(test::residentBytes()) - double(residentBefore), 48.0 * 1048576.0) << "resident memory grew";
}

}  // namespace
}  // namespace phasecast
