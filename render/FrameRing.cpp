#include "render/FrameRing.h"

#include "render/VolumeFormat.h"

#include <algorithm>
#include <cstring>

namespace phasecast::render {

using namespace fusion;

FrameRing::FrameRing(std::shared_ptr<const VolumeSequence> sequence, std::size_t slots) : sequence_(std::move(sequence)) {
    const VolumeTextureFormat f = volumeTextureFormat(sequence_->scalarType);
    const ivec3 d = sequence_->geometry.dims;
    slots = std::clamp<std::size_t>(slots, 2, sequence_->frameCount());
    for (std::size_t i = 0; i < slots; ++i) {
        Slot s;
        s.texture = gl::Texture::create3D(f.internal, d.x, d.y, d.z);
        s.texture.setLinearClamp();
        slots_.push_back(std::move(s));
    }
    staging_ = gl::Buffer::createMapped(stagingSlots_ * sequence_->bytesPerFrame());
}

FrameRing::~FrameRing() {
    // Workers write into the mapped staging memory: let them finish before it goes.
    for (auto& p : pending_)
        if (p.copy.valid()) p.copy.wait();
}

bool FrameRing::resident(std::size_t k) const {
    return std::any_of(slots_.begin(), slots_.end(), [&](const Slot& s) { return s.frame == long(k); });
}

bool FrameRing::pending(std::size_t k) const {
    return std::any_of(pending_.begin(), pending_.end(), [&](const Pending& p) { return p.frame == k; });
}

long FrameRing::freeStaging() const {
    for (std::size_t s = 0; s < stagingSlots_; ++s)
        if (std::none_of(pending_.begin(), pending_.end(), [&](const Pending& p) { return p.staging == s; })) return long(s);
    return -1;
}

long FrameRing::victim(const std::vector<std::size_t>& wanted) const {
    long best = -1;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
        const Slot& s = slots_[i];
        if (std::any_of(pending_.begin(), pending_.end(), [&](const Pending& p) { return p.slot == i; })) continue;
        if (s.frame >= 0 && std::find(wanted.begin(), wanted.end(), std::size_t(s.frame)) != wanted.end()) continue;
        if (best < 0) {
            best = long(i);
            continue;
        }
        const Slot& b = slots_[std::size_t(best)];
        const bool emptier = s.frame < 0 && b.frame >= 0;
        const bool older = (s.frame < 0) == (b.frame < 0) && s.lastUse < b.lastUse;
        if (emptier || older) best = long(i);
    }
    return best;
}

void FrameRing::request(const std::vector<std::size_t>& wanted) {
    ++clock_;
    for (Slot& s : slots_)
        if (s.frame >= 0 && std::find(wanted.begin(), wanted.end(), std::size_t(s.frame)) != wanted.end()) s.lastUse = clock_;
    advance(false);
    // Only as many frames as there are slots can be wanted at once; the most urgent go first.
    const std::size_t n = std::min(wanted.size(), slots_.size());
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = wanted[i];
        if (resident(k) || pending(k)) continue;
        if (!sequence_->frames[k]) continue;  // still being read: the nearest resident one is drawn
        // One slot always stays drawable: at most slots - 1 uploads in flight.
        if (pending_.size() + 1 >= slots_.size()) break;
        const long staging = freeStaging();
        if (staging < 0) break;
        const long slot = victim(std::vector<std::size_t>(wanted.begin(), wanted.begin() + std::ptrdiff_t(n)));
        if (slot < 0) break;
        Pending p;
        p.frame = k;
        p.slot = std::size_t(slot);
        p.staging = std::size_t(staging);
        std::byte* target = staging_.mapped() + p.staging * sequence_->bytesPerFrame();
        const FrameData source = sequence_->frames[k];
        p.copy = std::async(std::launch::async, [target, source] { std::memcpy(target, source->data(), source->size()); });
        pending_.push_back(std::move(p));
    }
}

void FrameRing::advance(bool wait) {
    const VolumeTextureFormat f = volumeTextureFormat(sequence_->scalarType);
    for (auto it = pending_.begin(); it != pending_.end();) {
        if (!it->transfer) {
            if (!wait && it->copy.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
                ++it;
                continue;
            }
            it->copy.get();
            // From here the slot's old frame is being overwritten: not drawable until the fence.
            slots_[it->slot].frame = -1;
            slots_[it->slot].texture.upload3DFrom(staging_, it->staging * sequence_->bytesPerFrame(), f.format, f.type);
            it->transfer = gl::Fence::insert();
        }
        if (wait) it->transfer.wait();
        if (!it->transfer.signalled()) {
            ++it;
            continue;
        }
        Slot& s = slots_[it->slot];
        s.frame = long(it->frame);
        s.lastUse = clock_;
        ++uploads_;
        it = pending_.erase(it);
    }
}

void FrameRing::finish() { advance(true); }

std::optional<FrameRing::Shown> FrameRing::nearest(std::size_t k) const {
    const long n = long(sequence_->frameCount());
    std::optional<Shown> best;
    long bestDistance = n + 1;
    for (const Slot& s : slots_) {
        if (s.frame < 0) continue;
        const long d = std::labs(s.frame - long(k));
        const long cyclic = std::min(d, n - d);
        if (cyclic < bestDistance) {
            bestDistance = cyclic;
            best = Shown{&s.texture, std::size_t(s.frame)};
        }
    }
    return best;
}

std::size_t FrameRing::bytes() const {
    std::size_t b = 0;  // the staging memory is host memory (client storage)
    for (const Slot& s : slots_) b += s.texture.bytes();
    return b;
}

}  // namespace phasecast::render
