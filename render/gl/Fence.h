// A GPU fence (glFenceSync) after a stretch of commands: polled without waiting, or waited on.
#pragma once

#include <epoxy/gl.h>

#include <utility>

namespace phasecast::render::gl {

class Fence {
public:
    Fence() = default;
    static Fence insert() {
        Fence f;
        f.sync_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        return f;
    }
    ~Fence() { if (sync_) glDeleteSync(sync_); }
    Fence(const Fence&) = delete;
    Fence& operator=(const Fence&) = delete;
    Fence(Fence&& o) noexcept : sync_(std::exchange(o.sync_, nullptr)) {}
    Fence& operator=(Fence&& o) noexcept {
        if (this != &o) {
            if (sync_) glDeleteSync(sync_);
            sync_ = std::exchange(o.sync_, nullptr);
        }
        return *this;
    }
    explicit operator bool() const { return sync_ != nullptr; }
    // True once the commands before the fence have completed; never blocks.
    bool signalled() const {
        const GLenum r = glClientWaitSync(sync_, GL_SYNC_FLUSH_COMMANDS_BIT, 0);
        return r == GL_ALREADY_SIGNALED || r == GL_CONDITION_SATISFIED;
    }
    void wait() const {
        while (!signalled()) glClientWaitSync(sync_, GL_SYNC_FLUSH_COMMANDS_BIT, 1000000);  // 1 ms slices
    }

private:
    GLsync sync_ = nullptr;
};

}  // namespace phasecast::render::gl
