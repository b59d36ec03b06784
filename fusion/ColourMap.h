// Colour maps for gray values in [0,1]: gray, hot (black-red-yellow-white) and cool
// (cyan-magenta). The GLSL colourMap in shaders/raycast/planes.glsl and shaders/reslice.comp
// mirrors colourMapRgb.
#pragma once

#include "fusion/Math.h"

#include <algorithm>

namespace phasecast::fusion {

enum class ColorMap { Gray, Hot, Cool };

inline dvec3 colourMapRgb(ColorMap map, double g) {
    switch (map) {
    case ColorMap::Hot: return glm::clamp(dvec3(3.0 * g, 3.0 * g - 1.0, 3.0 * g - 2.0), 0.0, 1.0);
    case ColorMap::Cool: return {g, 1.0 - g, 1.0};
    case ColorMap::Gray: break;
    }
    return dvec3(g);
}

}  // namespace phasecast::fusion
