// The colour maps of plane layers (grey, hot, cool) on the CPU: the legend of annotations draws
// them. shaders/raycast/planes.glsl colourMap() is the GPU side and must stay the same.
#pragma once

#include "fusion/Scene.h"

namespace phasecast::fusion {

const char* colourMapName(ColorMap map);
// The colour of grey level g in [0,1] (clamped).
dvec3 colourMapped(ColorMap map, double g);

}  // namespace phasecast::fusion
