#include "render/ShaderPreprocessor.h"

#include <regex>
#include <set>
#include <sstream>

namespace phasecast::render {

namespace {

struct Expander {
    const ShaderLoader& load;
    ExpandedShader out;
    std::set<std::string> once;        // files with #pragma once already included
    std::vector<std::string> stack;    // include chain, for cycles

    void emit(const std::string& line, const std::string& file, int n) {
        out.text += line;
        out.text += '\n';
        out.origin.emplace_back(file, n);
    }

    void expand(const std::string& name, const std::string& from, int fromLine) {
        for (const auto& s : stack)
            if (s == name) throw ShaderError(from + ":" + std::to_string(fromLine) + ": include cycle through " + name);
        if (once.count(name)) return;
        const std::optional<std::string> src = load(name);
        if (!src) {
            if (from.empty()) throw ShaderError(name + ": no such shader");
            throw ShaderError(from + ":" + std::to_string(fromLine) + ": cannot include \"" + name + "\": no such shader");
        }
        stack.push_back(name);
        static const std::regex include(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
        static const std::regex pragmaOnce(R"(^\s*#\s*pragma\s+once\s*$)");
        std::istringstream in(*src);
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            ++n;
            std::smatch m;
            if (std::regex_match(line, m, include)) {
                expand(m[1].str(), name, n);
            } else if (std::regex_match(line, pragmaOnce)) {
                once.insert(name);
                emit("", name, n);
            } else {
                emit(line, name, n);
            }
        }
        stack.pop_back();
    }
};

}  // namespace

ExpandedShader expandShader(const std::string& name, const ShaderLoader& load, const std::vector<std::string>& defines,
                            const std::string& version) {
    Expander e{load, {}, {}, {}};
    e.emit(version, "<variant>", 1);
    for (std::size_t i = 0; i < defines.size(); ++i) e.emit("#define " + defines[i], "<variant>", int(i) + 2);
    e.expand(name, "", 0);
    return std::move(e.out);
}

std::string ExpandedShader::mapLog(const std::string& log) const {
    static const std::regex mesa(R"(\b0:(\d+)\((\d+)\))");
    static const std::regex nvidia(R"(\b0\((\d+)\))");
    const auto where = [&](int line) {
        if (line >= 1 && line <= int(origin.size()))
            return origin[line - 1].first + ":" + std::to_string(origin[line - 1].second);
        return "line " + std::to_string(line);
    };
    std::string result;
    std::istringstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_search(line, m, mesa))
            line = m.prefix().str() + where(std::stoi(m[1].str())) + ":" + m[2].str() + m.suffix().str();
        else if (std::regex_search(line, m, nvidia))
            line = m.prefix().str() + where(std::stoi(m[1].str())) + m.suffix().str();
        result += line + "\n";
    }
    return result;
}

}  // namespace phasecast::render
