#include "render/ShaderSources.h"

#include "fusion/ColourMap.h"

#include <cctype>
#include <iterator>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace phasecast::render {

std::string colourMapTableSource() {
    std::string text = "// Made from fusion/ColourMap.h by render/ShaderSources.cpp.\n#define PC_COLOUR_MAPS " +
                       std::to_string(std::size(fusion::ColourMaps)) + "\n";
    for (const fusion::ColourMapInfo& m : fusion::ColourMaps) {
        std::string name = m.name;
        for (char& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
        text += "#define PC_COLOUR_MAP_" + name + " " + std::to_string(int(m.map)) + "\n";
    }
    return text;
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
