// An offscreen render target: an RGBA8 colour texture in a framebuffer object. Compute passes
// write it as an image (bindAsImage); it is read back into an RgbaImage (rows flipped to
// top-down) or blitted into the window's framebuffer.
#pragma once

#include "fusion/Image.h"
#include "render/gl/Object.h"
#include "render/gl/Texture.h"

namespace phasecast::render::gl {

class Framebuffer {
public:
    Framebuffer() = default;
    Framebuffer(int width, int height);

    void bindForDrawing() const;
    // The colour texture as a write-only RGBA8 image on `unit`.
    void bindAsImage(GLuint unit) const;
    fusion::RgbaImage read() const;
    // Copies the picture into the framebuffer `target` (0 = the window) at the same size.
    void blitTo(GLuint target) const;
    int width() const { return w_; }
    int height() const { return h_; }
    GLuint id() const { return fbo_.id(); }
    const Texture& colour() const { return colour_; }

private:
    Object<FramebufferKind> fbo_;
    Texture colour_;
    int w_ = 0, h_ = 0;
};

}  // namespace phasecast::render::gl
