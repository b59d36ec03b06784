#include "bench/LiveBench.h"

#include "io/igtl/IgtlBroadcaster.h"
#include "io/igtl/IgtlReceiver.h"
#include "render/LivePresenter.h"
#include "render/LiveTextureRing.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <thread>

namespace phasecast::bench {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t DisplayRing = 4;  // images the display may fall behind by before losing the oldest
constexpr std::size_t TextureSlots = 3;
constexpr double PeerWaitSeconds = 10.0, DrainSeconds = 2.0;

// A moving bar over a gradient, 8 frames (as `phasecast replay --synthetic`): content that
// changes from frame to frame, so that no layer can skip an unchanged upload.
std::vector<std::shared_ptr<const std::vector<std::byte>>> testFrames(ivec3 dims) {
    std::vector<std::shared_ptr<const std::vector<std::byte>>> frames;
    const std::size_t n = std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z);
    for (int f = 0; f < 8; ++f) {
        auto px = std::make_shared<std::vector<std::byte>>(n);
        for (std::size_t i = 0; i < n; ++i) {
            const int col = int(i % std::size_t(dims.x));
            (*px)[i] = std::byte(std::abs(col - (f + 1) * dims.x / 9) < dims.x / 40 + 1 ? 255 : (i / std::size_t(dims.x)) % 200);
        }
        frames.push_back(std::move(px));
    }
    return frames;
}

// The sender thread: waits for the receiver, then sends `count` frames paced at `rate`, each
// stamped with the steady clock as it is packed, and closes the connection.
void sendFrames(io::IgtlBroadcaster& out, const LiveCase& c, std::atomic<std::uint64_t>& sent, std::atomic<bool>& done,
                const std::atomic<bool>& stop) {
    const auto frames = testFrames(c.dims);
    const auto waitUntil = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(PeerWaitSeconds));
    while (out.peerCount() == 0 && Clock::now() < waitUntil && !stop) out.accept(std::chrono::milliseconds(100));
    const std::uint64_t count = out.peerCount() ? std::uint64_t(c.rateHz * c.seconds + 0.5) : 0;
    const auto start = Clock::now();
    for (std::uint64_t k = 0; k < count && !stop; ++k) {
        std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(double(k) / c.rateHz)));
        io::LiveImage image;
        image.dims = c.dims;
        image.pixels = frames[k % frames.size()];
        if (out.send(io::packImage("Image", io::liveClockSeconds(), image)) > 0) ++sent;
    }
    out.closeAll();
    done = true;
}

// The display loop's bookkeeping: uploads in flight by tag, and what became of each image.
struct Display {
    render::LiveTextureRing ring;
    render::LivePresenter presenter;
    struct Sent {
        double received = 0.0, stamped = 0.0;
    };
    std::map<std::uint64_t, Sent> inFlight;
    std::uint64_t nextTag = 1, lastShown = 0;
    LiveCaseResult r;
    std::vector<double> fromReceipt, fromStamp;

    explicit Display(const LiveCase& c) : ring(c.dims, fusion::ScalarType::UInt8, TextureSlots), presenter({c.dims.x, c.dims.y}, c.dims.z > 1) {}

    void take(std::vector<io::LiveMessage> got) {
        if (got.empty()) return;
        r.skipped += got.size() - 1;  // a display draws the newest
        const io::LiveMessage& m = got.back();
        const auto& image = std::get<io::LiveImage>(m.content);
        if (image.dims != ring.dims() || image.components != 1 || image.scalarType != fusion::ScalarType::UInt8)
            throw std::runtime_error("live: an image of another size or type than was sent");
        if (ring.upload(image.pixels->data(), nextTag)) inFlight[nextTag++] = {m.receivedSeconds, m.timestampSeconds};
    }
    void presentNewest() {
        const auto shown = ring.newest();
        if (!shown || shown->tag == lastShown) return;
        presenter.present(*shown->texture);
        const double now = io::liveClockSeconds();
        const auto it = inFlight.find(shown->tag);
        fromReceipt.push_back(now - it->second.received);
        fromStamp.push_back(now - it->second.stamped);
        ++r.presented;
        const auto past = inFlight.upper_bound(shown->tag);
        r.skipped += std::uint64_t(std::distance(inFlight.begin(), past)) - 1;  // overtaken while uploading
        inFlight.erase(inFlight.begin(), past);
        lastShown = shown->tag;
    }
};

}  // namespace

LatencyStats LatencyStats::of(std::vector<double> v) {
    LatencyStats s;
    s.count = v.size();
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) { return 1000.0 * v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))]; };
    s.p50Ms = at(0.5), s.p99Ms = at(0.99), s.maxMs = 1000.0 * v.back();
    return s;
}

nlohmann::json LatencyStats::toJson() const { return {{"count", count}, {"p50Ms", p50Ms}, {"p99Ms", p99Ms}, {"maxMs", maxMs}}; }

nlohmann::json LiveCaseResult::toJson() const {
    return {{"dims", {c.dims.x, c.dims.y, c.dims.z}}, {"rateHz", c.rateHz},       {"seconds", c.seconds},
            {"sent", sent},                           {"received", received},    {"presented", presented},
            {"skipped", skipped},                     {"dropped", dropped},      {"presentedHz", presentedHz},
            {"receiptToPresented", fromReceipt.toJson()}, {"stampToPresented", fromStamp.toJson()}};
}

std::string LiveCaseResult::line() const {
    char out[512];
    const std::string size = std::to_string(c.dims.x) + "x" + std::to_string(c.dims.y) + (c.dims.z > 1 ? "x" + std::to_string(c.dims.z) : "");
    std::snprintf(out, sizeof out,
                  "%-12s %5.0f Hz: sent %llu, received %llu, presented %llu (%.1f Hz), skipped %llu, dropped %llu; "
                  "receipt -> presented p50 %.2f p99 %.2f max %.2f ms; timestamp -> presented p50 %.2f p99 %.2f max %.2f ms",
                  size.c_str(), c.rateHz, (unsigned long long)sent, (unsigned long long)received, (unsigned long long)presented,
                  presentedHz, (unsigned long long)skipped, (unsigned long long)dropped, fromReceipt.p50Ms, fromReceipt.p99Ms,
                  fromReceipt.maxMs, fromStamp.p50Ms, fromStamp.p99Ms, fromStamp.maxMs);
    return out;
}

LiveCaseResult runLiveCase(const LiveCase& c) {
    Display d(c);  // the textures and the program first: building them takes a while
    io::IgtlBroadcaster out(0);
    std::unique_ptr<io::IgtlReceiver> receiver = io::IgtlReceiver::connect("127.0.0.1", out.port());
    const auto display = receiver->subscribe(DisplayRing, {}, io::IgtlReceiver::Kinds::Images);
    std::atomic<std::uint64_t> sent{0};
    std::atomic<bool> done{false}, stop{false};
    std::thread sender(sendFrames, std::ref(out), std::cref(c), std::ref(sent), std::ref(done), std::cref(stop));
    // A failure in the display loop stops the sender before the error leaves: never a joinable thread.
    struct Join {
        std::thread& t;
        std::atomic<bool>& stop;
        ~Join() {
            stop = true;
            if (t.joinable()) t.join();
        }
    } join{sender, stop};
    double doneAt = 0.0;
    for (;;) {
        std::vector<io::LiveMessage> got = display->waitTake(std::chrono::milliseconds(d.inFlight.empty() ? 2 : 0));
        const bool idle = got.empty();
        d.take(std::move(got));
        d.presentNewest();
        if (idle && !d.inFlight.empty()) std::this_thread::sleep_for(std::chrono::microseconds(100));  // the upload's fence
        const double now = io::liveClockSeconds();
        if (done && doneAt == 0.0) doneAt = now;
        const bool allIn = done && display->pushed() >= sent.load() && display->size() == 0 && d.inFlight.empty();
        if (allIn || (doneAt > 0.0 && now - doneAt > DrainSeconds)) break;
    }
    sender.join();
    receiver.reset();  // no more images arrive
    if (sent == 0) throw std::runtime_error("live: the receiver did not connect to 127.0.0.1:" + std::to_string(out.port()) + " within 10 s");
    LiveCaseResult& r = d.r;
    r.c = c;
    r.sent = sent;
    r.received = display->pushed();
    r.dropped = display->dropped() + d.ring.dropped() + display->takeAll().size() + d.inFlight.size();
    r.fromReceipt = LatencyStats::of(d.fromReceipt);
    r.fromStamp = LatencyStats::of(d.fromStamp);
    r.presentedHz = double(r.presented) / c.seconds;
    return r;
}

std::vector<LiveCase> liveCases(double seconds) {
    return {{{820, 616, 1}, 30.0, seconds}, {{820, 616, 1}, 60.0, seconds}, {{820, 616, 1}, 120.0, seconds}, {{128, 128, 128}, 20.0, seconds}};
}

}  // namespace phasecast::bench
