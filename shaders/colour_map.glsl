// colourMap(map, g): the colour maps of fusion/ColourMap.h for a gray value g in [0,1]; `map`
// is a fusion::ColorMap, named by the PC_COLOUR_MAP_* indices that colour_map_table.glsl (made
// from that table by render/ShaderSources) defines. The ramps are the table's, written out in
// the arithmetic the pictures were made with: evaluated from the table's slopes and offsets,
// the compiler fuses and reorders them differently and llvmpipe's pictures change in their last
// bits (up to 79 grey levels in a plane view). The reslice and fusion reference tests hold
// these against the CPU's table (fusion::colourMapRgb). Colour frames (map < 0) never come here.
#pragma once
#include "colour_map_table.glsl"

vec3 colourMap(int map, float g) {
    if (map == PC_COLOUR_MAP_HOT) return clamp(vec3(3.0 * g, 3.0 * g - 1.0, 3.0 * g - 2.0), 0.0, 1.0);
    if (map == PC_COLOUR_MAP_COOL) return vec3(g, 1.0 - g, 1.0);
    return vec3(g);
}
