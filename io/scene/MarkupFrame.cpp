#include "io/scene/MarkupFrame.h"

namespace phasecast::io {

std::string markupText(const Json& v, const std::string& key) {
    const auto it = v.find(key);
    return it != v.end() && it->is_string() ? it->get<std::string>() : std::string();
}

MarkupFrame readMarkupFrame(const Json& m, const std::filesystem::path& file, const std::string& pointer) {
    MarkupFrame frame;
    const std::string system = m.contains("coordinateSystem") ? markupText(m, "coordinateSystem") : "LPS";
    if (system != "LPS" && system != "RAS") failAt(file, childPointer(pointer, "coordinateSystem"), "\"LPS\" or \"RAS\"");
    frame.ras = system == "RAS";
    if (m.contains("coordinateUnits")) {
        const Json& u = m["coordinateUnits"];
        const std::string unit = u.is_string() ? u.get<std::string>() : u.is_array() && !u.empty() && u[0].is_string() ? u[0].get<std::string>() : "";
        if (unit == "um") frame.mmPerUnit = 0.001;
        else if (unit != "mm") failAt(file, childPointer(pointer, "coordinateUnits"), "\"mm\" or \"um\"");
    }
    return frame;
}

}  // namespace phasecast::io
