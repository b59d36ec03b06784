// phasecast replay: a PLUS sequence sent over OpenIGTLink as PLUS Server sends a tracked frame:
// the IMAGE (device "Image_<world>", its matrix the image's pose in that frame when the chain
// Image -> world is known and valid; else device "Image", posed in the Image frame itself), then
// a TRANSFORM for each valid transform of the frame (device "ProbeToTracker", ...), all with
// the frame's recorded timestamp. Paced by the timestamps or by --rate.
#include "commands/LiveCommands.h"
#include "commands/LiveInterrupt.h"
#include "Options.h"

#include "io/InputError.h"
#include "io/ecg/WfdbRecord.h"
#include "io/igtl/IgtlBroadcaster.h"
#include "io/tracked/TrackedSequenceReader.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

namespace phasecast::app {

namespace {

using Clock = std::chrono::steady_clock;

// Frame k's send time after the start, in seconds; loops go on after one frame period.
struct Schedule {
    std::vector<double> times;  // recorded timestamps
    double period = 1.0 / 30.0;
    bool byRate = false;

    double offset(std::size_t k) const {  // seconds after the first frame, k over all loops
        const std::size_t n = times.size(), loop = k / n, i = k % n;
        const double cycle = (byRate ? 0.0 : times.back() - times.front()) + period;
        if (byRate) return double(k) * period;
        return double(loop) * cycle + (times[i] - times.front());
    }
    double timestamp(std::size_t k) const {  // the timestamp frame k is sent with
        const std::size_t n = times.size(), loop = k / n, i = k % n;
        // Loops go on one recorded frame period after the last frame.
        const double recorded = n >= 2 ? (times.back() - times.front()) / double(n - 1) : 1.0 / 30.0;
        return times[i] + double(loop) * (times.back() - times.front() + recorded);
    }
};

Schedule scheduleOf(const fusion::TrackedSequence& seq, double rate) {
    Schedule s;
    for (const auto& f : seq.frames) s.times.push_back(f.timestampSeconds);
    bool increasing = true;
    for (std::size_t i = 1; i < s.times.size(); ++i) increasing = increasing && s.times[i] > s.times[i - 1];
    if (rate == 0.0) s.period = 0.0, s.byRate = true;  // as fast as the peers take them
    else if (rate > 0.0) s.period = 1.0 / rate, s.byRate = true;
    else if (!increasing) s.byRate = true;  // no usable timing: 30 frames a second
    else if (s.times.size() >= 2) s.period = (s.times.back() - s.times.front()) / double(s.times.size() - 1);
    return s;
}

// A moving bar over a gradient, 8 frames, uint8: a stand-in for a scanner in benchmarks.
fusion::TrackedSequence syntheticSequence(const std::string& size) {
    ivec3 dims{1, 1, 1};
    std::vector<int> sizes;
    for (std::size_t at = 0; at <= size.size();) {
        const std::size_t x = std::min(size.find('x', at), size.size());
        int v = 0;
        const auto [p, ec] = std::from_chars(size.data() + at, size.data() + x, v);
        sizes.push_back(ec == std::errc() && p == size.data() + x ? v : 0);
        at = x + 1;
    }
    if (sizes.size() >= 2 && sizes.size() <= 3) dims = {sizes[0], sizes[1], sizes.size() == 3 ? sizes[2] : 1};
    if (sizes.size() < 2 || sizes.size() > 3 || dims.x < 1 || dims.y < 1 || dims.z < 1 || dims.x > 4096 || dims.y > 4096 || dims.z > 1024 ||
        double(dims.x) * dims.y * dims.z > 256.0 * 1048576.0)
        throw UsageError("replay: --synthetic: expected WxH or WxHxD, at most 256 MiB, found '" + size + "'");
    fusion::TrackedSequence seq;
    seq.images.geometry.dims = dims;
    seq.images.geometry.spacing = dvec3(0.2);
    for (int f = 0; f < 8; ++f) {
        auto px = std::make_shared<std::vector<std::byte>>(std::size_t(dims.x) * dims.y * dims.z);
        for (std::size_t i = 0; i < px->size(); ++i) {
            const int col = int(i % std::size_t(dims.x));
            (*px)[i] = std::byte(std::abs(col - (f + 1) * dims.x / 9) < dims.x / 40 + 1 ? 255 : (i / std::size_t(dims.x)) % 200);
        }
        seq.images.frames.push_back(px);
        seq.images.framePhases.push_back(f / 8.0);
        seq.frames.push_back({f / 30.0, true, {}, {}});
    }
    return seq;
}

void sendFrame(io::IgtlBroadcaster& out, const fusion::TrackedSequence& seq, std::size_t i, double timestamp, const ReplayArgs& args) {
    io::LiveImage image;
    image.scalarType = seq.images.scalarType;
    image.components = seq.images.components;
    image.dims = seq.images.geometry.dims;
    image.pixels = seq.images.frames[i];
    bool ok = false;
    const std::optional<dmat4> posed = seq.worldFromIndex(i, args.world, &ok);
    const bool inWorld = posed && ok;
    image.frameFromIndex = inWorld ? *posed : seq.images.geometry.worldFromIndex();
    out.send(io::packImage(inWorld ? "Image_" + args.world : "Image", timestamp, image));
    for (const auto& [name, t] : seq.frames[i].transforms)
        if (t.ok && name.size() <= 20) out.send(io::packTransform(name, timestamp, t.toFromFrom));
}

// An ECG sent beside the frames: sample i at the first frame's timestamp + i / rate, each sample
// sent before the first frame whose timestamp is not earlier than its own.
struct EcgStream {
    std::vector<float> millivolts;
    double rateHz = 0.0, start = 0.0;
    std::size_t next = 0;

    void sendUntil(io::IgtlBroadcaster& out, double timestamp) {
        for (; next < millivolts.size() && start + double(next) / rateHz <= timestamp; ++next)
            out.send(io::packSensor("ECG", start + double(next) / rateHz, {double(millivolts[next])}));
    }
};

std::optional<EcgStream> ecgOf(const ReplayArgs& args, double start) {
    if (args.ecg.empty()) return std::nullopt;
    const io::EcgRecord record = io::readWfdbRecord(args.ecg);
    EcgStream e;
    try {
        e.millivolts = args.ecgLead.empty() ? record.millivolts.at(0) : record.lead(args.ecgLead);
    } catch (const std::out_of_range&) {
        throw io::InputError(args.ecg, "signals", args.ecgLead.empty() ? "no signal" : "no lead '" + args.ecgLead + "'");
    }
    e.rateHz = record.sampleRateHz;
    e.start = start;
    return e;
}

// Waits for the first peer; false when interrupted or past --wait.
bool awaitPeer(io::IgtlBroadcaster& out, LiveInterrupt& interrupt, double waitSeconds) {
    const auto start = Clock::now();
    while (out.peerCount() == 0) {
        if (interrupt.requested()) return false;
        if (waitSeconds > 0.0 && std::chrono::duration<double>(Clock::now() - start).count() > waitSeconds) return false;
        out.accept(std::chrono::milliseconds(100));
    }
    return true;
}

}  // namespace

int runReplay(const ReplayArgs& args) {
    if (args.world.empty() || args.world.size() > 14) throw UsageError("replay: --world: expected a frame name of 1 to 14 characters");
    if (args.source.empty() && args.synthetic.empty()) throw UsageError("replay: give a PLUS sequence or --synthetic WxH[xD]");
    io::TrackedSequenceOptions options;
    options.calibration = args.calibration;
    const bool synthetic = !args.synthetic.empty();
    const fusion::TrackedSequence seq = synthetic ? syntheticSequence(args.synthetic) : io::readTrackedSequence(args.source, options);
    if (seq.frames.empty()) throw UsageError("replay: " + args.source.string() + " holds no frames");
    const Schedule schedule = scheduleOf(seq, args.rate);
    std::optional<EcgStream> ecg = ecgOf(args, schedule.timestamp(0));
    LiveInterrupt interrupt;
    std::unique_ptr<io::IgtlBroadcaster> server;
    try {
        server = std::make_unique<io::IgtlBroadcaster>(args.port);
    } catch (const std::runtime_error& e) {
        // OpenIGTLink's server socket does not reuse addresses: a port just closed stays taken
        // for a minute (TIME_WAIT).
        throw UsageError("replay: --igtl-listen: " + std::string(e.what()) + " (in use, or closed less than a minute ago?)");
    }
    io::IgtlBroadcaster& out = *server;
    const std::string name = synthetic ? "a " + args.synthetic + " test pattern" : args.source.filename().string();
    std::fprintf(stderr, "replay: %zu frames of %s on port %d, waiting for a peer\n", seq.frames.size(), name.c_str(), out.port());
    std::fflush(stderr);
    if (!awaitPeer(out, interrupt, args.waitSeconds)) {
        std::fprintf(stderr, "replay: no peer connected\n");
        return interrupt.signal() ? 0 : 1;
    }
    const std::size_t total = args.maxFrames > 0 ? std::size_t(args.maxFrames) : args.loop ? SIZE_MAX : seq.frames.size();
    const auto start = Clock::now();
    auto lastStatus = start;
    std::size_t sent = 0;
    for (std::size_t k = 0; k < total && !interrupt.requested(); ++k) {
        const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(schedule.offset(k)));
        while (Clock::now() < due && !interrupt.requested()) std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(20)));
        out.accept(std::chrono::milliseconds(0));
        if (ecg) ecg->sendUntil(out, schedule.timestamp(k));
        // A synthetic frame carries the steady clock at sending: a receiver on this machine can
        // time the whole path from it.
        sendFrame(out, seq, k % seq.frames.size(), synthetic ? io::liveClockSeconds() : schedule.timestamp(k), args);
        ++sent;
        if (!args.quiet && Clock::now() - lastStatus > std::chrono::seconds(1)) {
            lastStatus = Clock::now();
            std::fprintf(stderr, "replay: frame %zu, %zu peer(s)\n", sent, out.peerCount());
        }
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    out.closeAll();
    std::fprintf(stderr, "replay: sent %zu frames, %.1f MB in %.2f s (%.1f MB/s), %llu peer(s) dropped\n", sent,
                 double(out.bytesSent()) / 1e6, seconds, seconds > 0 ? double(out.bytesSent()) / 1e6 / seconds : 0.0,
                 (unsigned long long)out.peersDropped());
    return 0;
}

}  // namespace phasecast::app
