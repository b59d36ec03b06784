// Coloured segments over a view rectangle another pass has drawn (shaders/lines.comp): only
// the pixels on a line are written. The layout renderer draws the world cursor's marker over the
// 3D view with it.
#pragma once

#include "fusion/SliceDrawing.h"
#include "render/ViewRect.h"
#include "render/gl/Framebuffer.h"
#include "render/gl/Program.h"

#include <vector>

namespace phasecast::render {

class LinePass {
public:
    // Segments in the rectangle's top-down pixel coordinates; at most MaxSliceLines are drawn.
    void draw(const std::vector<fusion::ColouredSegment>& lines, double halfWidth, const gl::Framebuffer& target,
              ViewRect rect);

private:
    gl::Program program_;
};

}  // namespace phasecast::render
