#include "viewer/Script.h"

#include "Options.h"

#include <map>
#include <sstream>
#include <stdexcept>

namespace phasecast::app {

const ScriptCommandEntry* findScriptCommand(const std::string& name) {
    static const std::map<std::string, const ScriptCommandEntry*> byName = [] {
        std::map<std::string, const ScriptCommandEntry*> out;
        for (const ScriptCommandEntry& e : scriptCommands())
            if (!out.emplace(e.name, &e).second) throw std::logic_error(std::string("script command listed twice: ") + e.name);
        return out;
    }();
    const auto found = byName.find(name);
    return found == byName.end() ? nullptr : found->second;
}

const std::vector<std::string>& scriptCommandHelp() {
    static const std::vector<std::string> lines = [] {
        std::vector<std::string> out;
        std::map<std::string, const char*> byName;  // the help is sorted by name
        for (const ScriptCommandEntry& e : scriptCommands()) byName.emplace(e.name, e.usage);
        for (const auto& [name, usage] : byName) out.push_back(usage);
        return out;
    }();
    return lines;
}

std::vector<ScriptCommand> parseScript(const std::string& text) {
    std::vector<ScriptCommand> out;
    std::string part;
    std::string normalized = text;
    for (char& c : normalized)
        if (c == '\n') c = ';';
    std::stringstream commands(normalized);
    while (std::getline(commands, part, ';')) {
        std::stringstream words(part);
        ScriptCommand c;
        words >> c.name;
        if (c.name.empty()) continue;
        for (std::string w; words >> w;) c.args.push_back(w);
        c.text = part.substr(part.find_first_not_of(" \t"));
        const ScriptCommandEntry* sig = findScriptCommand(c.name);
        if (!sig) throw UsageError("--script: unknown command '" + c.name + "' (see docs/USER_GUIDE.md)");
        const int n = int(c.args.size());
        if (n < sig->minArgs || n > sig->maxArgs)
            throw UsageError("--script: '" + c.text + "': expected " + sig->usage);
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace phasecast::app
