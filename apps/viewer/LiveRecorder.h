// `phasecast view SCENE --record FILE.igs.mha`: every tracked frame that arrives on a live
// stream, written as a PLUS sequence by the writer `phasecast receive --record` uses
// (io/tracked/TrackedSequenceRecorder.h, frames assembled by io/igtl/TrackedFrameAssembler.h),
// durable twice a second. It runs on a thread of its own with rings of its own (deep enough for
// a second or two of a slow disk), so that the display's rate never loses a recorded frame.
#pragma once

#include "io/igtl/IgtlReceiver.h"
#include "io/output/OutputFile.h"

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace phasecast::io {
class TrackedSequenceRecorder;
}

namespace phasecast::app {

class LiveRecorder {
public:
    // Checks and creates the target (io::OutputError when refused).
    LiveRecorder(const std::filesystem::path& target, io::Overwrite overwrite);
    ~LiveRecorder();  // takes what is left, syncs, and stops the thread
    LiveRecorder(const LiveRecorder&) = delete;
    LiveRecorder& operator=(const LiveRecorder&) = delete;

    // Records from this receiver from now on (a reconnect by the user gives a new one); null stops.
    void follow(io::IgtlReceiver* receiver, const std::string& device);
    std::size_t frameCount() const { return frames_.load(); }
    std::uint64_t refused() const { return refused_.load(); }  // frames of another size than the first
    std::uint64_t lost() const;  // messages its rings dropped (the disk fell behind)
    std::string describe() const;  // "recording 120 frames to FILE (98.2 MB), ECG 9 R peaks"

private:
    void run();

    std::filesystem::path target_;
    std::unique_ptr<io::TrackedSequenceRecorder> recorder_;
    mutable std::mutex mutex_;
    std::shared_ptr<io::LiveMessageRing> images_, messages_;
    std::uint64_t lostBefore_ = 0;  // drops of the rings followed before
    std::atomic<std::size_t> frames_{0};
    std::atomic<std::uint64_t> refused_{0}, bytes_{0}, rPeaks_{0};  // rPeaks_: detected in the recorded ECG
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

}  // namespace phasecast::app
