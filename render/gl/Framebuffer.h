// An offscreen render target: an RGBA8 colour renderbuffer in a framebuffer object, read back
// into an RgbaImage (rows flipped to top-down).
#pragma once

#include "fusion/Image.h"
#include "render/gl/Object.h"

namespace phasecast::render::gl {

class Framebuffer {
public:
    Framebuffer() = default;
    Framebuffer(int width, int height);

    void bindForDrawing() const;
    fusion::RgbaImage read() const;
    int width() const { return w_; }
    int height() const { return h_; }
    GLuint id() const { return fbo_.id(); }

private:
    Object<FramebufferKind> fbo_;
    Object<RenderbufferKind> colour_;
    int w_ = 0, h_ = 0;
};

}  // namespace phasecast::render::gl
