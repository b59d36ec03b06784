#include "render/gl/Framebuffer.h"

#include <cstring>
#include <stdexcept>

namespace phasecast::render::gl {

Framebuffer::Framebuffer(int width, int height) : w_(width), h_(height) {
    colour_ = Texture::create2D(GL_RGBA8, width, height);
    colour_.setNearestClamp();
    GLuint fb = 0;
    glCreateFramebuffers(1, &fb);
    fbo_ = Object<FramebufferKind>::wrap(fb);
    glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT0, colour_.id(), 0);
    if (glCheckNamedFramebufferStatus(fb, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("framebuffer incomplete");
}

void Framebuffer::bindForDrawing() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, w_, h_);
}

void Framebuffer::bindAsImage(GLuint unit) const {
    glBindImageTexture(unit, colour_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
}

void Framebuffer::blitTo(GLuint target) const {
    // Compute passes wrote the colour texture as an image: make those writes visible first.
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT);
    glBlitNamedFramebuffer(fbo_.id(), target, 0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

fusion::RgbaImage Framebuffer::read() const {
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT);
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
