#include "render/gl/Framebuffer.h"

#include <cstring>
#include <stdexcept>

namespace phasecast::render::gl {

Framebuffer::Framebuffer(int width, int height) : w_(width), h_(height) {
    GLuint rb = 0, fb = 0;
    glCreateRenderbuffers(1, &rb);
    colour_ = Object<RenderbufferKind>::wrap(rb);
    glNamedRenderbufferStorage(rb, GL_RGBA8, width, height);
    glCreateFramebuffers(1, &fb);
    fbo_ = Object<FramebufferKind>::wrap(fb);
    glNamedFramebufferRenderbuffer(fb, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    if (glCheckNamedFramebufferStatus(fb, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("framebuffer incomplete");
}

void Framebuffer::bindForDrawing() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, w_, h_);
}

fusion::RgbaImage Framebuffer::read() const {
    fusion::RgbaImage image(w_, h_);
    std::vector<std::uint8_t> bottomUp(image.pixels.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glNamedFramebufferReadBuffer(fbo_.id(), GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
    glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    const std::size_t row = std::size_t(w_) * 4;
    for (int y = 0; y < h_; ++y) std::memcpy(image.at(0, y), bottomUp.data() + std::size_t(h_ - 1 - y) * row, row);
    return image;
}

}  // namespace phasecast::render::gl
