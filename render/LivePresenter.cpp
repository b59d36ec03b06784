#include "render/LivePresenter.h"

#include "render/Bindings.h"
#include "render/gl/Fence.h"

#include <epoxy/gl.h>

namespace phasecast::render {

LivePresenter::LivePresenter(ivec2 size, bool volume)
    : target_(size.x, size.y), program_(gl::Program::buildCompute("live_present.comp", volume ? std::vector<std::string>{"LIVE_3D"} : std::vector<std::string>{})) {
    glProgramUniform2i(program_.id(), program_.location("uViewport"), size.x, size.y);
}

void LivePresenter::present(const gl::Texture& frame) {
    program_.use();
    frame.bind(PC_UNIT_PLANE_A);
    target_.bindAsImage(PC_IMAGE_OUTPUT);
    program_.dispatchCovering({target_.width(), target_.height()});
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    gl::Fence::insert().wait();  // the draw is complete: the frame could be swapped to the screen now
}

}  // namespace phasecast::render
