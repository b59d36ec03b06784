// The live benchmark on llvmpipe: the presenter draws exactly the frame that was uploaded (2D,
// and a volume's middle slice), and a short case over 127.0.0.1 accounts for every frame
// (received = presented + skipped + dropped) with latencies that are ordered and non-negative,
// the timestamp's never shorter than the receipt's (the stamp comes before the receipt).
#include "support/GlFixture.h"

#include "bench/LiveBench.h"
#include "render/LivePresenter.h"
#include "render/LiveTextureRing.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

namespace phasecast::bench {
namespace {

class LiveBenchTest : public test::GlTest {};

// Uploads `frame` through a ring, presents it once on the GPU, returns the picture.
fusion::RgbaImage presented(ivec3 dims, const std::vector<std::uint8_t>& frame) {
    render::LiveTextureRing ring(dims, fusion::ScalarType::UInt8, 3);
    render::LivePresenter presenter({dims.x, dims.y}, dims.z > 1);
    EXPECT_TRUE(ring.upload(frame.data(), 7));
    std::optional<render::LiveTextureRing::Ready> ready;
    for (int i = 0; i < 2000 && !ready; ++i) {
        ready = ring.newest();
        if (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_TRUE(ready && ready->tag == 7);
    if (ready) presenter.present(*ready->texture);
    return presenter.picture();
}

TEST_F(LiveBenchTest, PresenterDrawsEveryPixelOfTheFrame) {
    const ivec3 dims{37, 23, 1};  // odd sizes: no texel may be missed or doubled
    std::vector<std::uint8_t> frame(std::size_t(dims.x * dims.y));
    for (std::size_t i = 0; i < frame.size(); ++i) frame[i] = std::uint8_t((i * 37 + 11) % 251);
    const fusion::RgbaImage picture = presented(dims, frame);
    ASSERT_EQ(picture.width, dims.x);
    ASSERT_EQ(picture.height, dims.y);
    int wrong = 0;
    for (int y = 0; y < dims.y; ++y)
        for (int x = 0; x < dims.x; ++x) {
            const std::uint8_t* p = picture.at(x, dims.y - 1 - y);  // row 0 of the frame is GL's bottom row
            wrong += std::abs(int(p[0]) - int(frame[std::size_t(y * dims.x + x)])) > 1 || p[0] != p[1] || p[3] != 255;
        }
    EXPECT_EQ(wrong, 0);
}

TEST_F(LiveBenchTest, PresenterDrawsTheVolumesMiddleSlice) {
    const ivec3 dims{12, 9, 5};
    std::vector<std::uint8_t> volume(std::size_t(dims.x * dims.y * dims.z));
    for (std::size_t i = 0; i < volume.size(); ++i) volume[i] = std::uint8_t(40 * (i / std::size_t(dims.x * dims.y)) + i % 31);
    const fusion::RgbaImage picture = presented(dims, volume);
    int wrong = 0;
    for (int y = 0; y < dims.y; ++y)
        for (int x = 0; x < dims.x; ++x)
            wrong += std::abs(int(picture.at(x, dims.y - 1 - y)[0]) - int(volume[std::size_t((2 * dims.y + y) * dims.x + x)])) > 1;
    EXPECT_EQ(wrong, 0);
}

void expectOrdered(const LatencyStats& s, std::uint64_t count) {
    EXPECT_EQ(s.count, count);
    EXPECT_GE(s.p50Ms, 0.0);
    EXPECT_LE(s.p50Ms, s.p99Ms);
    EXPECT_LE(s.p99Ms, s.maxMs);
    EXPECT_LT(s.maxMs, 5000.0);
}

TEST_F(LiveBenchTest, ShortCaseAccountsForEveryFrame) {
    const LiveCase c{{64, 48, 1}, 20.0, 0.5};  // 10 frames in half a second
    const LiveCaseResult r = runLiveCase(c);
    EXPECT_EQ(r.sent, 10u);
    EXPECT_EQ(r.received, r.sent);  // loopback TCP loses nothing
    EXPECT_EQ(r.received, r.presented + r.skipped + r.dropped);
    EXPECT_GE(r.presented, 1u);
    expectOrdered(r.fromReceipt, r.presented);
    expectOrdered(r.fromStamp, r.presented);
    EXPECT_GE(r.fromStamp.p50Ms, r.fromReceipt.p50Ms);
    EXPECT_GE(r.fromStamp.maxMs, r.fromReceipt.maxMs);
    const nlohmann::json j = r.toJson();
    for (const char* key : {"dims", "rateHz", "seconds", "sent", "received", "presented", "skipped", "dropped", "presentedHz"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["receiptToPresented"]["count"], r.presented);
    EXPECT_EQ(j["dims"], nlohmann::json({64, 48, 1}));
}

}  // namespace
}  // namespace phasecast::bench
