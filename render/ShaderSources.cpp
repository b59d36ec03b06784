#include "render/ShaderSources.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace phasecast::render {

std::optional<std::string> loadShaderSource(const std::string& name) {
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
