#include "render/LinePass.h"

#include "render/Bindings.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace phasecast::render {

void LinePass::draw(const std::vector<fusion::ColouredSegment>& lines, double halfWidth, const gl::Framebuffer& target,
                    ViewRect rect) {
    if (lines.empty()) return;
    if (!program_.id()) program_ = gl::Program::buildCompute("lines.comp", {});
    const gl::Program& p = program_;
    const std::size_t n = std::min(lines.size(), fusion::MaxSliceLines);
    glProgramUniform2i(p.id(), p.location("uViewport"), rect.size.x, rect.size.y);
    glProgramUniform2i(p.id(), p.location("uViewportOrigin"), rect.origin.x, rect.origin.y);
    p.set("uLineCount", int(n));
    p.set("uLineHalfWidth", float(halfWidth));
    for (std::size_t k = 0; k < n; ++k) {
        const fusion::PixelSegment& s = lines[k].segment;
        p.set("uLines[" + std::to_string(k) + "]", glm::vec4(float(s.a.x), float(s.a.y), float(s.b.x), float(s.b.y)));
        p.set("uLineColours[" + std::to_string(k) + "]", glm::vec3(lines[k].colour));
    }
    target.bindAsImage(PC_IMAGE_OUTPUT);
    // The march wrote these pixels as an image too: its writes must land before ours.
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    p.dispatchCovering(rect.size);
}

}  // namespace phasecast::render
