// The GPU side of a live modality: a ring of a few frame textures that newly arrived frames are
// uploaded into, so that drawing never waits on an upload and an upload never overwrites a
// texture the GPU may still be reading. Each upload is fenced; the texture to draw is the newest
// one whose fence has signalled. When every other slot is still in flight (the GPU is behind),
// the new frame is dropped and counted rather than stalling the render loop.
#pragma once

#include "fusion/Math.h"
#include "fusion/VolumeSequence.h"
#include "render/gl/Fence.h"
#include "render/gl/Texture.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace phasecast::render {

class LiveTextureRing {
public:
    // `slots` >= 2 textures of dims (2D when dims.z == 1) of one scalar type.
    LiveTextureRing(ivec3 dims, fusion::ScalarType type, std::size_t slots = 3);
    // A live plane's ring: frames of fusion::PlaneTexels (RG16 value and sector mask for gray,
    // RGBA8 for colour), what the plane passes sample as they sample resident plane frames.
    static LiveTextureRing planeTexels(ivec2 size, bool colour, std::size_t slots = 3);

    // Starts uploading a frame (dims and type as the ring's); `tag` comes back with it from
    // newest() once it is on the GPU. False (the frame dropped) when no slot is free.
    bool upload(const void* pixels, std::uint64_t tag);

    struct Ready {
        const gl::Texture* texture = nullptr;
        std::uint64_t tag = 0;
    };
    // The newest frame whose upload has completed; never waits.
    std::optional<Ready> newest();

    ivec3 dims() const { return dims_; }
    fusion::ScalarType scalarType() const { return type_; }
    std::uint64_t dropped() const { return dropped_; }

private:
    struct Slot {
        gl::Texture texture;
        gl::Fence uploaded;
        std::uint64_t tag = 0, sequence = 0;  // sequence 0: never filled
        bool ready = false;
    };
    LiveTextureRing(ivec3 dims, fusion::ScalarType type, std::size_t slots, unsigned internal, unsigned format, unsigned pixelType);
    ivec3 dims_;
    fusion::ScalarType type_;
    unsigned format_ = 0, pixelType_ = 0;  // the upload's GL format and type
    std::vector<Slot> slots_;
    std::uint64_t next_ = 1, dropped_ = 0;
    long shown_ = -1;  // the slot newest() last returned: kept until a newer one is ready
};

}  // namespace phasecast::render
