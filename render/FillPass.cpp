#include "render/FillPass.h"

#include "render/Bindings.h"

#include <epoxy/gl.h>

namespace phasecast::render {

void FillPass::fill(const std::vector<ViewRect>& rects, Rgba8 colour, const gl::Framebuffer& target) {
    if (rects.empty()) return;
    if (!program_.id()) program_ = gl::Program::buildCompute("fill.comp", {});
    const gl::Program& p = program_;
    p.set("uColour", glm::vec4(colour[0], colour[1], colour[2], colour[3]) / 255.0f);
    target.bindAsImage(PC_IMAGE_OUTPUT);
    const GLint size = p.location("uViewport"), origin = p.location("uViewportOrigin");
    for (const ViewRect& r : rects) {
        if (r.size.x <= 0 || r.size.y <= 0) continue;
        glProgramUniform2i(p.id(), size, r.size.x, r.size.y);
        glProgramUniform2i(p.id(), origin, r.origin.x, r.origin.y);
        p.dispatchCovering(r.size);
    }
}

}  // namespace phasecast::render
