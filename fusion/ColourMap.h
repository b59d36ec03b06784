// The colour maps of gray values g in [0,1], as one table of data: each map's name (scene files,
// scripts), its legend label, the other spellings it is read under, and its three channels,
// each a clamped ramp clamp(slope * g + offset, 0, 1). Gray, hot (black-red-yellow-white) and
// cool (cyan-magenta) are ramps, evaluated here in the arithmetic the pictures were made with.
// The GPU (shaders/colour_map.glsl) names the maps by this table's indices (made into GLSL by
// render/ShaderSources) and writes the same ramps out, in the arithmetic its pictures were made
// with (it says why); the reslice and fusion reference tests hold the two together.
#pragma once

#include "fusion/Math.h"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phasecast::fusion {

// The values index ColourMaps (and the GPU's table): append only.
enum class ColorMap { Gray, Hot, Cool };

struct ColourMapInfo {
    ColorMap map;
    const char* name;     // in scene files and scripts
    const char* label;    // in the legend of annotated pictures
    const char* alias;    // another spelling read as this map; nullptr when none
    std::array<double, 3> slope, offset;
};

inline constexpr ColourMapInfo ColourMaps[] = {
    {ColorMap::Gray, "gray", "grey", "grey", {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}},
    {ColorMap::Hot, "hot", "hot", nullptr, {3.0, 3.0, 3.0}, {0.0, -1.0, -2.0}},
    {ColorMap::Cool, "cool", "cool", nullptr, {1.0, -1.0, 0.0}, {0.0, 1.0, 1.0}},
};

inline const ColourMapInfo& colourMapInfo(ColorMap map) { return ColourMaps[std::size_t(map)]; }
inline const char* colourMapName(ColorMap map) { return colourMapInfo(map).name; }
inline const char* colourMapLabel(ColorMap map) { return colourMapInfo(map).label; }

// The map a name or alias stands for.
inline std::optional<ColorMap> parseColourMap(std::string_view text) {
    for (const ColourMapInfo& m : ColourMaps)
        if (text == m.name || (m.alias && text == m.alias)) return m.map;
    return std::nullopt;
}

// Every name, then every alias: what a reader accepts.
inline std::vector<std::string> colourMapSpellings() {
    std::vector<std::string> names;
    for (const ColourMapInfo& m : ColourMaps) names.emplace_back(m.name);
    for (const ColourMapInfo& m : ColourMaps)
        if (m.alias) names.emplace_back(m.alias);
    return names;
}

// The colour of gray level g in [0,1] (callers clamp it; colourMapped clamps first).
inline dvec3 colourMapRgb(ColorMap map, double g) {
    const ColourMapInfo& m = colourMapInfo(map);
    return glm::clamp(dvec3(m.slope[0] * g + m.offset[0], m.slope[1] * g + m.offset[1], m.slope[2] * g + m.offset[2]), 0.0, 1.0);
}
inline dvec3 colourMapped(ColorMap map, double g) { return colourMapRgb(map, std::clamp(g, 0.0, 1.0)); }

}  // namespace phasecast::fusion
