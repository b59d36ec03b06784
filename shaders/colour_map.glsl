// colourMap(map, g): the colour maps of fusion/ColourMap.h for a gray value g in [0,1], each
// channel a clamped ramp clamp(slope * g + offset, 0, 1). The ramps are that table's, given as
// PC_COLOUR_MAP_* by colour_map_table.glsl, which render/ShaderSources makes from it: the one
// home of the numbers. `map` is a fusion::ColorMap (>= 0; colour frames do not come here).
#pragma once
#include "colour_map_table.glsl"

const vec3 kColourMapSlope[PC_COLOUR_MAPS] = vec3[](PC_COLOUR_MAP_SLOPES);
const vec3 kColourMapOffset[PC_COLOUR_MAPS] = vec3[](PC_COLOUR_MAP_OFFSETS);

vec3 colourMap(int map, float g) { return clamp(kColourMapSlope[map] * g + kColourMapOffset[map], 0.0, 1.0); }
