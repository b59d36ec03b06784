// The right to use the GPU for one item: `--jobs J` lets J worker processes render at once and
// as many more load their next item meanwhile. The J slots are lock files in a folder that the
// batch names in PHASECAST_BATCH_SLOTS ("FOLDER:J"); a worker holds an flock on one of them
// while it renders. The kernel drops the lock when the process ends, however it ends, so a
// crashed worker never keeps a slot. Without the variable (an item run by hand) there is no wait.
#pragma once

#include <filesystem>
#include <string>

namespace phasecast::app::batch {

class RenderSlot {
public:
    // Blocks until a slot is free (polling every 10 ms; a render takes far longer).
    static RenderSlot acquire();
    // The environment value that hands `jobs` slots in `folder` to worker processes.
    static std::string environmentValue(const std::filesystem::path& folder, int jobs);

    RenderSlot(RenderSlot&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
    RenderSlot(const RenderSlot&) = delete;
    RenderSlot& operator=(const RenderSlot&) = delete;
    RenderSlot& operator=(RenderSlot&&) = delete;
    ~RenderSlot();

private:
    explicit RenderSlot(int fd) : fd_(fd) {}
    int fd_ = -1;
};

}  // namespace phasecast::app::batch
