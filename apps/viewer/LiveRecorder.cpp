#include "viewer/LiveRecorder.h"

#include "io/igtl/TrackedFrameAssembler.h"
#include "io/tracked/TrackedSequenceRecorder.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <vector>

namespace phasecast::app {

namespace {

constexpr double SyncSeconds = 0.5;   // durable at least once a second, with margin (as `receive`)
constexpr double QuietSeconds = 0.5;  // a frame waits this long for transforms of its time
constexpr std::size_t ImageRing = 64;
constexpr std::size_t MessageRing = 8192;

// Both rings' messages in the order they arrived (one producer per peer stamps them in order).
std::vector<io::LiveMessage> inOrder(std::vector<io::LiveMessage> a, std::vector<io::LiveMessage> b) {
    std::vector<io::LiveMessage> out;
    out.reserve(a.size() + b.size());
    std::merge(std::make_move_iterator(a.begin()), std::make_move_iterator(a.end()), std::make_move_iterator(b.begin()),
               std::make_move_iterator(b.end()), std::back_inserter(out),
               [](const io::LiveMessage& x, const io::LiveMessage& y) { return x.receivedSeconds < y.receivedSeconds; });
    return out;
}

}  // namespace

LiveRecorder::LiveRecorder(const std::filesystem::path& target, io::Overwrite overwrite)
    : target_(target), recorder_(std::make_unique<io::TrackedSequenceRecorder>(target, overwrite)) {
    thread_ = std::thread([this] { run(); });
}

LiveRecorder::~LiveRecorder() {
    stop_ = true;
    thread_.join();
}

void LiveRecorder::follow(io::IgtlReceiver* receiver, const std::string& device) {
    std::lock_guard lock(mutex_);
    // The rings followed so far stay with the thread until drained; their drops are counted.
    if (images_) lostBefore_ += images_->dropped() + messages_->dropped();
    images_ = receiver ? receiver->subscribe(ImageRing, device, io::IgtlReceiver::Kinds::Images) : nullptr;
    // The tracked frame's transforms come under their own names ("ProbeToTracker"), not the image's.
    messages_ = receiver ? receiver->subscribe(MessageRing, {}, io::IgtlReceiver::Kinds::NotImages) : nullptr;
}

std::uint64_t LiveRecorder::lost() const {
    std::lock_guard lock(mutex_);
    return lostBefore_ + (images_ ? images_->dropped() + messages_->dropped() : 0);
}

std::string LiveRecorder::describe() const {
    char text[512];
    const std::string ecg = rPeaks_.load() ? ", ECG " + std::to_string(rPeaks_.load()) + " R peaks" : std::string();
    std::snprintf(text, sizeof text, "recording %zu frames to %s (%.1f MB)%s%s", frameCount(), target_.filename().string().c_str(),
                  double(bytes_.load()) / 1e6, ecg.c_str(), lost() ? ", messages lost: the disk fell behind" : "");
    return text;
}

void LiveRecorder::run() {
    io::TrackedFrameAssembler assembler;
    const auto add = [&](const std::optional<io::RecordedFrame>& f) {
        if (f && !recorder_->add(*f)) ++refused_;
        frames_ = recorder_->frameCount();
        bytes_ = recorder_->dataBytes();
        rPeaks_ = assembler.ecg().peaks().size();
    };
    double lastSync = io::liveClockSeconds();
    for (bool last = false; !last;) {
        last = stop_.load();  // one more round after the stop: what came before it is written
        std::shared_ptr<io::LiveMessageRing> images, messages;
        {
            std::lock_guard lock(mutex_);
            images = images_, messages = messages_;
        }
        if (images) {
            std::vector<io::LiveMessage> a = images->waitTake(std::chrono::milliseconds(last ? 0 : 20));
            for (const io::LiveMessage& m : inOrder(std::move(a), messages->takeAll())) add(assembler.add(m));
        } else if (!last) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        const double now = io::liveClockSeconds();
        add(last ? assembler.flush(now) : assembler.flush(now, QuietSeconds));
        if (last || now - lastSync >= SyncSeconds) recorder_->sync(), lastSync = now;
    }
}

}  // namespace phasecast::app
