// phasecast receive: an OpenIGTLink stream taken headless (a client of igtl://HOST:PORT, or a
// server with --listen), its status once a second, and with --record every tracked frame that
// arrived written as a PLUS sequence, synced twice a second.
#include "commands/LiveCommands.h"
#include "commands/GpuLatency.h"
#include "commands/LiveInterrupt.h"
#include "Options.h"

#include "io/InputError.h"
#include "io/igtl/IgtlAddress.h"
#include "io/igtl/IgtlReceiver.h"
#include "io/igtl/TrackedFrameAssembler.h"
#include "io/tracked/TrackedSequenceRecorder.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <optional>
#include <cstdio>

namespace phasecast::app {

namespace {

constexpr double SyncSeconds = 0.5;   // durable at least once a second, with margin
constexpr double QuietSeconds = 0.5;  // a frame waits this long for transforms of its time
constexpr std::size_t ImageRing = 64;      // 32 MB of 820x616 frames: a second or two of a slow disk
constexpr std::size_t MessageRing = 8192;  // transforms, ECG samples (a few hundred a second)

struct Recording {
    std::unique_ptr<io::TrackedSequenceRecorder> recorder;
    io::TrackedFrameAssembler assembler;
    std::uint64_t refused = 0;  // frames of another size or type than the first

    void add(const std::optional<io::RecordedFrame>& f) {
        if (f && recorder && !recorder->add(*f)) ++refused;
    }
};

// Both rings' messages in the order they arrived (one producer per peer stamps them in order).
std::vector<io::LiveMessage> takeInOrder(io::LiveMessageRing& images, io::LiveMessageRing& others, std::chrono::milliseconds wait) {
    std::vector<io::LiveMessage> a = images.waitTake(wait), b = others.takeAll(), out;
    out.reserve(a.size() + b.size());
    std::merge(std::make_move_iterator(a.begin()), std::make_move_iterator(a.end()), std::make_move_iterator(b.begin()),
               std::make_move_iterator(b.end()), std::back_inserter(out),
               [](const io::LiveMessage& x, const io::LiveMessage& y) { return x.receivedSeconds < y.receivedSeconds; });
    return out;
}

std::unique_ptr<io::IgtlReceiver> openReceiver(const ReceiveArgs& args, io::IgtlReceiverOptions options, std::string& device) {
    if (args.listenPort >= 0) {
        try {
            return io::IgtlReceiver::listen(args.listenPort, options);
        } catch (const std::runtime_error& e) {
            throw UsageError("receive: --listen: " + std::string(e.what()) + " (in use, or closed less than a minute ago?)");
        }
    }
    if (args.address.empty()) throw UsageError("receive: give igtl://HOST:PORT or --listen PORT");
    io::IgtlAddress a;
    try {
        a = io::parseIgtlAddress(args.address, "receive", "address");
    } catch (const io::InputError& e) {
        throw UsageError(e.what());
    }
    device = a.device;
    return io::IgtlReceiver::connect(a.host, a.port, options);
}

}  // namespace

int runReceive(const ReceiveArgs& args) {
    io::IgtlReceiverOptions options;
    options.limits.maxMessageBytes = std::uint64_t(args.maxMessageMiB * 1048576.0);
    Recording rec;
    if (!args.record.empty())
        rec.recorder = std::make_unique<io::TrackedSequenceRecorder>(args.record, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
    LiveInterrupt interrupt;  // before the network threads start, so that they inherit the mask
    // The benchmark's GL context first: making it takes a while, and frames would go by meanwhile.
    std::unique_ptr<GpuLatency> gpu = args.gpuLatency ? std::make_unique<GpuLatency>() : nullptr;
    std::string device;
    std::unique_ptr<io::IgtlReceiver> receiver = openReceiver(args, options, device);
    auto imageRing = receiver->subscribe(ImageRing, device, io::IgtlReceiver::Kinds::Images);
    auto messageRing = receiver->subscribe(MessageRing, device, io::IgtlReceiver::Kinds::NotImages);
    // The benchmark's display: the newest image or two, as a render loop takes them.
    auto displayRing = gpu ? receiver->subscribe(4, device, io::IgtlReceiver::Kinds::Images) : nullptr;
    if (args.listenPort >= 0) std::fprintf(stderr, "receive: listening on port %d\n", receiver->port());
    std::fflush(stderr);
    const double start = io::liveClockSeconds();
    double lastSync = start, lastStatus = start;
    std::uint64_t images = 0;
    double enoughAt = 0.0;  // when the --frames-th image came: its transforms may follow it
    bool done = false;
    while (!done) {
        done = interrupt.requested();
        const io::LiveStreamStatus status = receiver->status();  // before taking: what it says has been delivered
        if (gpu) gpu->step(*displayRing, std::chrono::milliseconds(1));
        for (const io::LiveMessage& m : takeInOrder(*imageRing, *messageRing, std::chrono::milliseconds(gpu ? 0 : 20))) {
            if (m.type == "IMAGE" && args.frames > 0 && images >= std::uint64_t(args.frames)) continue;  // beyond --frames
            if (m.type == "IMAGE") ++images;
            rec.add(rec.assembler.add(m));  // its ECG's R peaks too (recorded with the frames)
        }
        const double now = io::liveClockSeconds();
        rec.add(rec.assembler.flush(now, QuietSeconds));
        if (rec.recorder && now - lastSync >= SyncSeconds) rec.recorder->sync(), lastSync = now;
        if (!args.quiet && now - lastStatus >= 1.0) {
            lastStatus = now;
            std::fprintf(stderr, "receive: %s%s\n", io::describeLiveStatus(receiver->status()).c_str(), rec.assembler.ecg().describe().c_str());
        }
        if (args.frames > 0 && images >= std::uint64_t(args.frames) && enoughAt == 0.0) enoughAt = now;
        const bool enough = enoughAt > 0.0 && ((rec.recorder && rec.recorder->frameCount() >= std::size_t(args.frames)) ||
                                               now - enoughAt >= QuietSeconds);
        done = done || enough || (args.seconds > 0.0 && now - start >= args.seconds) ||
               (args.untilClosed && status.connections > 0 && !status.connected && imageRing->size() == 0 && messageRing->size() == 0);
    }
    const io::LiveStreamStatus final = receiver->status();
    receiver.reset();  // stops the threads: nothing more arrives
    for (const io::LiveMessage& m : takeInOrder(*imageRing, *messageRing, std::chrono::milliseconds(0))) {
        rec.add(rec.assembler.add(m));
    }
    rec.add(rec.assembler.flush(io::liveClockSeconds()));
    std::fprintf(stderr, "receive: %s%s\n", io::describeLiveStatus(final).c_str(), rec.assembler.ecg().describe().c_str());
    if (gpu) std::fprintf(stderr, "receive: %s\n", gpu->summary().c_str());
    if (rec.recorder) {
        rec.recorder->sync();
        std::fprintf(stderr, "receive: recorded %zu frames to %s (%.1f MB)", rec.recorder->frameCount(), args.record.c_str(),
                     double(rec.recorder->dataBytes()) / 1e6);
        if (rec.refused) std::fprintf(stderr, ", %llu frames of another size refused", (unsigned long long)rec.refused);
        if (rec.assembler.droppedExtras())
            std::fprintf(stderr, ", %llu ECG samples or messages dropped (no frame came for them)", (unsigned long long)rec.assembler.droppedExtras());
        if (rec.assembler.skippedVolumes()) std::fprintf(stderr, ", %llu 3D images not recorded", (unsigned long long)rec.assembler.skippedVolumes());
        std::fprintf(stderr, "\n");
    }
    return 0;
}

}  // namespace phasecast::app
