#include "render/ShaderSources.h"

#include "fusion/ColourMap.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace phasecast::render {

std::string colourMapTableSource() {
    std::string slopes, offsets;
    const auto vec3 = [](const std::array<double, 3>& v) {
        char text[96];  // %.17g: each double exactly, so that the GPU's float is the CPU's rounded
        std::snprintf(text, sizeof text, "vec3(%.17g, %.17g, %.17g)", v[0], v[1], v[2]);
        return std::string(text);
    };
    for (const fusion::ColourMapInfo& m : fusion::ColourMaps) {
        slopes += (slopes.empty() ? "" : ", ") + vec3(m.slope);
        offsets += (offsets.empty() ? "" : ", ") + vec3(m.offset);
    }
    return "// Made from fusion/ColourMap.h by render/ShaderSources.cpp.\n#define PC_COLOUR_MAPS " +
           std::to_string(std::size(fusion::ColourMaps)) + "\n#define PC_COLOUR_MAP_SLOPES " + slopes +
           "\n#define PC_COLOUR_MAP_OFFSETS " + offsets + "\n";
}

std::optional<std::string> loadShaderSource(const std::string& name) {
    if (name == ColourMapTableName) return colourMapTableSource();
    if (const char* dir = std::getenv("PHASECAST_SHADER_DIR")) {
        std::ifstream in(std::filesystem::path(dir) / name);
        if (!in) return std::nullopt;
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    const auto& sources = embeddedShaderSources();
    const auto it = sources.find(name);
    if (it == sources.end()) return std::nullopt;
    return std::string(it->second);
}

}  // namespace phasecast::render
