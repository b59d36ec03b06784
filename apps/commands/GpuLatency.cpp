#include "commands/GpuLatency.h"

#include "render/GlContext.h"
#include "render/LiveTextureRing.h"

#include <algorithm>
#include <iterator>
#include <cstdio>
#include <map>
#include <optional>
#include <vector>

namespace phasecast::app {

struct GpuLatency::Impl {
    std::unique_ptr<render::HeadlessContext> context = render::HeadlessContext::create();
    std::optional<render::LiveTextureRing> ring;
    struct Sent {
        double received = 0.0, stamped = 0.0;
    };
    std::map<std::uint64_t, Sent> inFlight;  // by tag, uploads not yet shown
    std::uint64_t nextTag = 1, lastShown = 0, skipped = 0, superseded = 0;
    std::vector<double> fromReceipt, fromStamp;  // seconds
};

GpuLatency::GpuLatency() : impl_(std::make_unique<Impl>()) { render::requireGl45(); }
GpuLatency::~GpuLatency() = default;

void GpuLatency::step(io::LiveMessageRing& display, std::chrono::milliseconds wait) {
    Impl& d = *impl_;
    std::vector<io::LiveMessage> got = display.waitTake(wait);
    if (!got.empty()) {
        d.skipped += got.size() - 1;  // a display draws the newest
        const io::LiveMessage& m = got.back();
        const auto& image = std::get<io::LiveImage>(m.content);
        if (!d.ring || d.ring->dims() != image.dims || d.ring->scalarType() != image.scalarType) d.ring.emplace(image.dims, image.scalarType, 3);
        if (image.components == 1 && d.ring->upload(image.pixels->data(), d.nextTag)) {
            d.inFlight[d.nextTag] = {m.receivedSeconds, m.timestampSeconds};
            ++d.nextTag;
        }
    }
    if (!d.ring) return;
    const auto shown = d.ring->newest();
    if (!shown || shown->tag == d.lastShown) return;
    const double now = io::liveClockSeconds();
    const auto it = d.inFlight.find(shown->tag);
    if (it != d.inFlight.end()) {
        d.fromReceipt.push_back(now - it->second.received);
        // A stamp from this machine's steady clock lies within minutes of now; others do not.
        if (std::abs(now - it->second.stamped) < 60.0) d.fromStamp.push_back(now - it->second.stamped);
    }
    // Uploads older than the one shown were overtaken before they completed: never drawn.
    const auto past = d.inFlight.upper_bound(shown->tag);
    d.superseded += std::uint64_t(std::distance(d.inFlight.begin(), past)) - (it != d.inFlight.end() ? 1 : 0);
    d.inFlight.erase(d.inFlight.begin(), past);
    d.lastShown = shown->tag;
}

std::string GpuLatency::summary() const {
    const Impl& d = *impl_;
    const auto percentiles = [](std::vector<double> v) {
        if (v.empty()) return std::string("none");
        std::sort(v.begin(), v.end());
        const auto at = [&](double q) { return 1000.0 * v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))]; };
        char line[128];
        std::snprintf(line, sizeof line, "p50 %.2f ms, p99 %.2f ms, max %.2f ms", at(0.5), at(0.99), 1000.0 * v.back());
        return std::string(line);
    };
    char head[256];
    std::snprintf(head, sizeof head,
                  "GPU (%s): %zu frames became the frame to draw; %llu skipped for a newer one on arrival, %llu overtaken "
                  "while uploading, %llu dropped with no free texture",
                  render::glRendererString().c_str(), d.fromReceipt.size(), (unsigned long long)d.skipped,
                  (unsigned long long)d.superseded, (unsigned long long)(d.ring ? d.ring->dropped() : 0));
    std::string out = head;
    out += "\n  receipt -> on the GPU: " + percentiles(d.fromReceipt);
    if (!d.fromStamp.empty()) out += "\n  message timestamp -> on the GPU: " + percentiles(d.fromStamp);
    return out;
}

}  // namespace phasecast::app
