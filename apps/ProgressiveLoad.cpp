#include "ProgressiveLoad.h"

#include "SceneLoading.h"

#include "io/VolumeReader.h"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace phasecast::app {

bool opensProgressively(const std::filesystem::path& file) { return io::volumeFormatOf(file) == "NIfTI"; }

namespace {
struct Stopped {};  // thrown inside the worker's frame callback when the load is abandoned
}  // namespace

struct ProgressiveLoad::Shared {
    std::mutex mutex;
    std::condition_variable changed;
    std::optional<fusion::VolumeSequence> header;
    std::deque<std::pair<std::size_t, fusion::FrameData>> arrived;
    std::exception_ptr failure;
    bool finished = false;
    bool stop = false;
    // A frame buffer given back after its upload, for the next frame to be read into: the reader
    // then writes pages that are there already instead of faulting in (and zeroing) fresh ones,
    // which is about a tenth of the inflate's time (docs/PERFORMANCE.md). One is enough: while
    // frame k + 1 is read, frame k is uploaded and given back for frame k + 2.
    std::shared_ptr<std::vector<std::byte>> spare;
};

ProgressiveLoad::ProgressiveLoad(std::filesystem::path file, io::Progress progress)
    : shared_(std::make_shared<Shared>()), file_(std::move(file)) {
    worker_ = std::thread([shared = shared_, file = file_, progress = std::move(progress)] {
        io::FrameByFrame to;
        to.onHeader = [&](const fusion::VolumeSequence& header) {
            const std::lock_guard lock(shared->mutex);
            shared->header = header;
            shared->changed.notify_all();
        };
        to.onFrame = [&](std::size_t k, fusion::FrameData data) {
            const std::lock_guard lock(shared->mutex);
            if (shared->stop) throw Stopped{};
            shared->arrived.emplace_back(k, std::move(data));
            shared->changed.notify_all();
        };
        to.buffers = [&](std::size_t bytes) {
            const std::lock_guard lock(shared->mutex);
            std::shared_ptr<std::vector<std::byte>> buffer = std::move(shared->spare);
            if (buffer && buffer->size() != bytes) buffer.reset();
            return buffer;
        };
        std::exception_ptr failure;
        try {
            io::readVolumeFrameByFrame(file, to, progress);
        } catch (const Stopped&) {
        } catch (...) {
            failure = std::current_exception();
        }
        const std::lock_guard lock(shared->mutex);
        shared->failure = failure;
        shared->finished = true;
        shared->spare.reset();  // no frame is read any more
        shared->changed.notify_all();
    });
}

ProgressiveLoad::~ProgressiveLoad() {
    {
        const std::lock_guard lock(shared_->mutex);
        shared_->stop = true;
    }
    if (worker_.joinable()) worker_.join();
}

fusion::Scene ProgressiveLoad::firstScene() {
    {
        std::unique_lock lock(shared_->mutex);
        shared_->changed.wait(lock, [&] { return shared_->finished || (shared_->header && !shared_->arrived.empty()); });
        if (!shared_->header || shared_->arrived.empty()) {
            if (shared_->failure) std::rethrow_exception(shared_->failure);
            throw std::runtime_error("the read of " + file_.string() + " ended without a frame");
        }
        sequence_ = std::make_shared<fusion::VolumeSequence>(*shared_->header);
    }
    deliver();
    return sceneOfSequence(sequence_, file_);
}

std::size_t ProgressiveLoad::deliver() {
    std::deque<std::pair<std::size_t, fusion::FrameData>> arrived;
    std::exception_ptr failure;
    {
        const std::lock_guard lock(shared_->mutex);
        std::swap(arrived, shared_->arrived);
        failure = shared_->failure;
    }
    for (auto& [k, data] : arrived) sequence_->frames.at(k) = std::move(data);
    joined_ += arrived.size();
    if (failure && arrived.empty()) {
        markMissingFrames(failure);
        std::rethrow_exception(failure);
    }
    return arrived.size();
}

void ProgressiveLoad::markMissingFrames(const std::exception_ptr& failure) {
    if (!sequence_->missingFrames.empty()) return;
    // The reader hands frames over in file order: those after the ones joined never came (an
    // empty entry before them is a frame released after its upload, not a missing one).
    for (std::size_t k = joined_; k < sequence_->frames.size(); ++k) sequence_->missingFrames.push_back(k);
    try {
        std::rethrow_exception(failure);
    } catch (const std::exception& e) {
        sequence_->missingReason = e.what();
    } catch (...) {
        sequence_->missingReason = "the read failed";
    }
}

void ProgressiveLoad::waitForFrame(std::size_t k) {
    while (joined_ <= k && joined_ < total()) {
        {
            std::unique_lock lock(shared_->mutex);
            shared_->changed.wait(lock, [&] { return shared_->finished || !shared_->arrived.empty(); });
        }
        if (deliver() == 0 && joined_ < total()) {
            const std::lock_guard lock(shared_->mutex);
            if (shared_->finished && shared_->arrived.empty())
                throw std::runtime_error("the read of " + file_.string() + " ended after " + std::to_string(joined_) + " frames");
        }
    }
}

void ProgressiveLoad::waitForAll() { waitForFrame(total() - 1); }

bool ProgressiveLoad::complete() const { return sequence_ && joined_ == sequence_->frameCount(); }

std::size_t ProgressiveLoad::total() const { return sequence_ ? sequence_->frameCount() : 0; }

void ProgressiveLoad::releaseHostFrame(std::size_t k) {
    if (!sequence_ || k >= sequence_->frames.size() || !sequence_->frames[k]) return;
    fusion::FrameData frame = std::move(sequence_->frames[k]);
    ++released_;
    if (frame.use_count() == 1) {  // held nowhere else: the reader may have it for a later frame
        const std::lock_guard lock(shared_->mutex);
        if (!shared_->finished && !shared_->spare) {
            // Only NIfTI opens progressively, and its reader makes every frame as a non-const
            // vector (make_shared): writing it again through this cast is sound.
            shared_->spare = std::const_pointer_cast<std::vector<std::byte>>(std::move(frame));
            return;
        }
    }
    frame.reset();
#if defined(__GLIBC__)
    // The frames were allocated on the reading thread, in its malloc arena, where glibc keeps
    // freed memory for reuse (its mmap threshold rises after the first large free); the textures
    // are allocated elsewhere and cannot reuse it. Giving the free pages back keeps host memory
    // at one copy of the data (measured: 1.6 x instead of 1.1 x at 20 x 96^3 without this).
    malloc_trim(0);
#endif
}

}  // namespace phasecast::app
