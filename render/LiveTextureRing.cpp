#include "render/LiveTextureRing.h"

#include "render/VolumeFormat.h"

#include <stdexcept>

namespace phasecast::render {

LiveTextureRing::LiveTextureRing(ivec3 dims, fusion::ScalarType type, std::size_t slots)
    : LiveTextureRing(dims, type, slots, volumeTextureFormat(type).internal, volumeTextureFormat(type).format,
                      volumeTextureFormat(type).type) {}

LiveTextureRing LiveTextureRing::planeTexels(ivec2 size, bool colour, std::size_t slots) {
    return colour ? LiveTextureRing({size.x, size.y, 1}, fusion::ScalarType::UInt8, slots, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE)
                  : LiveTextureRing({size.x, size.y, 1}, fusion::ScalarType::UInt16, slots, GL_RG16, GL_RG, GL_UNSIGNED_SHORT);
}

LiveTextureRing::LiveTextureRing(ivec3 dims, fusion::ScalarType type, std::size_t slots, unsigned internal, unsigned format,
                                 unsigned pixelType)
    : dims_(dims), type_(type), format_(format), pixelType_(pixelType) {
    if (slots < 2) throw std::invalid_argument("LiveTextureRing: at least 2 slots");
    slots_.resize(slots);
    for (Slot& s : slots_) {
        s.texture = dims.z == 1 ? gl::Texture::create2D(internal, dims.x, dims.y) : gl::Texture::create3D(internal, dims.x, dims.y, dims.z);
        s.texture.setLinearClamp();
    }
}

bool LiveTextureRing::upload(const void* pixels, std::uint64_t tag) {
    // A slot that is neither shown nor still uploading: the oldest such.
    long target = -1;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
        Slot& s = slots_[i];
        if (long(i) == shown_) continue;
        if (s.uploaded && !s.ready && !s.uploaded.signalled()) continue;  // in flight
        if (target < 0 || s.sequence < slots_[std::size_t(target)].sequence) target = long(i);
    }
    if (target < 0) {
        ++dropped_;
        return false;
    }
    Slot& s = slots_[std::size_t(target)];
    if (dims_.z == 1) s.texture.upload2D(format_, pixelType_, pixels);
    else s.texture.upload3D(format_, pixelType_, pixels);
    s.uploaded = gl::Fence::insert();
    s.tag = tag;
    s.sequence = next_++;
    s.ready = false;
    return true;
}

std::optional<LiveTextureRing::Ready> LiveTextureRing::newest() {
    long best = shown_;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
        Slot& s = slots_[i];
        if (s.sequence == 0) continue;
        if (!s.ready && s.uploaded && s.uploaded.signalled()) s.ready = true;
        if (s.ready && (best < 0 || s.sequence > slots_[std::size_t(best)].sequence)) best = long(i);
    }
    if (best < 0) return std::nullopt;
    shown_ = best;
    return Ready{&slots_[std::size_t(best)].texture, slots_[std::size_t(best)].tag};
}

}  // namespace phasecast::render
