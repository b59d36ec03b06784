// Expands a GLSL file: a #version line, then prepended #defines (the variant), then the file
// with every `#include "name"` replaced by that file (each included once). Keeps, for every
// output line, the file and line it came from, so that driver logs point at the real source.
// Pure: no GL, unit-tested on its own.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace phasecast::render {

class ShaderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ExpandedShader {
    std::string text;
    std::vector<std::pair<std::string, int>> origin;  // per output line (index = line - 1)

    // Rewrites "0:LINE(COL)" (Mesa) and "0(LINE)" (NVIDIA) in a driver log as "file:line".
    std::string mapLog(const std::string& log) const;
};

using ShaderLoader = std::function<std::optional<std::string>(const std::string& name)>;

// Throws ShaderError ("file:line: ...") for a missing include or an include cycle.
ExpandedShader expandShader(const std::string& name, const ShaderLoader& load,
                            const std::vector<std::string>& defines,
                            const std::string& version = "#version 450 core");

}  // namespace phasecast::render
