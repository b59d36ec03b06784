// A volume sequence over the GPU memory budget, streamed through a ring of textures: a fixed
// number of frame slots, filled ahead of the phase clock in playback direction and evicted least
// recently used. Uploads never make playback wait: a worker thread copies the frame into
// persistently mapped staging memory, the GL thread then starts a DMA transfer from it, and a
// fence says when the slot may be drawn. Until then the nearest resident frame is shown, and the
// caller is told so. A frame whose host data has not arrived yet (a progressive read) is not
// uploaded until it has; the nearest resident frame stands in for it meanwhile.
#pragma once

#include "fusion/VolumeSequence.h"
#include "render/gl/Buffer.h"
#include "render/gl/Fence.h"
#include "render/gl/Texture.h"

#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <vector>

namespace phasecast::render {

class FrameRing {
public:
    // `slots` >= 2 textures of one frame each, and two frames of staging memory.
    FrameRing(std::shared_ptr<const fusion::VolumeSequence> sequence, std::size_t slots);
    FrameRing(FrameRing&&) = default;
    FrameRing& operator=(FrameRing&&) = default;
    ~FrameRing();

    // The frames playback needs, most urgent first (the current frame, the next one, then ahead
    // in playback direction). Starts uploads for those not resident, evicting the least recently
    // used slots that hold none of them; moves started uploads on. Never waits.
    void request(const std::vector<std::size_t>& wanted);
    // Blocks until every started upload is resident (exports, tests).
    void finish();

    struct Shown {
        const gl::Texture* texture = nullptr;
        std::size_t frame = 0;  // the frame the texture holds: `k` itself, or the nearest resident
    };
    // The resident frame nearest to k in the cycle; empty while nothing is resident.
    std::optional<Shown> nearest(std::size_t k) const;
    bool resident(std::size_t k) const;

    std::size_t slotCount() const { return slots_.size(); }
    std::size_t bytes() const;  // GPU memory: the slots (staging is host memory)
    std::size_t uploads() const { return uploads_; }

private:
    struct Slot {
        gl::Texture texture;
        long frame = -1;  // resident frame, -1 when empty or being filled
        std::uint64_t lastUse = 0;
    };
    struct Pending {
        std::size_t frame = 0, slot = 0, staging = 0;
        std::future<void> copy;  // the worker's copy into staging memory
        gl::Fence transfer;      // set once the DMA transfer from staging has been issued
    };
    void advance(bool wait);
    bool pending(std::size_t frame) const;
    long freeStaging() const;
    long victim(const std::vector<std::size_t>& wanted) const;

    std::shared_ptr<const fusion::VolumeSequence> sequence_;
    std::vector<Slot> slots_;
    std::vector<Pending> pending_;
    gl::Buffer staging_;
    std::size_t stagingSlots_ = 2;
    std::uint64_t clock_ = 0;
    std::size_t uploads_ = 0;
};

}  // namespace phasecast::render
