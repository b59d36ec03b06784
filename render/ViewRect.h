// Where a view's pixels go in a render target: its lower-left pixel (GL convention, y up) and
// its size. Layouts place several views in one target; a single view fills it.
#pragma once

#include "fusion/Math.h"

namespace phasecast::render {

struct ViewRect {
    ivec2 origin{0, 0};
    ivec2 size{0, 0};
};

}  // namespace phasecast::render
