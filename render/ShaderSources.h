// Access to the shader sources: the copies embedded at build time, or, when the environment
// variable PHASECAST_SHADER_DIR names a folder, the files there (edit shaders without rebuilding);
// and the one source made from C++ data, the colour maps' table.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace phasecast::render {

const std::map<std::string, std::string_view>& embeddedShaderSources();  // generated
// A shader file by name; ColourMapTableName is made from fusion's colour-map table instead.
std::optional<std::string> loadShaderSource(const std::string& name);

// The colour maps of fusion's table as GLSL #defines: PC_COLOUR_MAPS and each map's index,
// PC_COLOUR_MAP_<NAME> (PC_COLOUR_MAP_HOT 1), included by shaders/colour_map.glsl.
inline constexpr const char* ColourMapTableName = "colour_map_table.glsl";
std::string colourMapTableSource();

}  // namespace phasecast::render
