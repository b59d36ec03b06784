#include "fusion/ColourMaps.h"

#include <algorithm>

namespace phasecast::fusion {

const char* colourMapName(ColorMap map) {
    switch (map) {
    case ColorMap::Hot: return "hot";
    case ColorMap::Cool: return "cool";
    case ColorMap::Gray: break;
    }
    return "grey";
}

dvec3 colourMapped(ColorMap map, double g) {
    g = std::clamp(g, 0.0, 1.0);
    switch (map) {
    case ColorMap::Hot: return glm::clamp(dvec3(3.0 * g, 3.0 * g - 1.0, 3.0 * g - 2.0), 0.0, 1.0);
    case ColorMap::Cool: return {g, 1.0 - g, 1.0};
    case ColorMap::Gray: break;
    }
    return dvec3(g);
}

}  // namespace phasecast::fusion
