#include "render/CurrentContext.h"

#include <epoxy/gl.h>

namespace phasecast::render {

void waitForGpu() { glFinish(); }

DrawTargetScope::DrawTargetScope(unsigned framebuffer) {
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    previous_ = GLuint(previous);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
}

DrawTargetScope::~DrawTargetScope() { glBindFramebuffer(GL_DRAW_FRAMEBUFFER, previous_); }

}  // namespace phasecast::render
