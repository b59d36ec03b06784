// Access to the shader sources: the copies embedded at build time, or, when the environment
// variable PHASECAST_SHADER_DIR names a folder, the files there (edit shaders without rebuilding).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace phasecast::render {

const std::map<std::string, std::string_view>& embeddedShaderSources();  // generated
std::optional<std::string> loadShaderSource(const std::string& name);

}  // namespace phasecast::render
