#include "io/scene/PhaseTransformList.h"

#include "io/InputError.h"
#include "io/JsonFields.h"
#include "io/InputFiles.h"
#include "io/scene/ItkTransformFile.h"
#include "io/MatrixText.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace phasecast::io {

fusion::Registration readPhaseTransformList(const std::filesystem::path& file) {
    requireRegularFile(file);
    std::ifstream in(file);
    if (!in) throw InputError(file, "", "cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    // Syntax errors by line and column, numbers out of range by JSON pointer.
    const nlohmann::json j = parseJsonText(text.str(), file);
    if (!j.is_object() || j.value("format", std::string()) != "phasecast-phase-transforms")
        throw InputError(file, "format", "expected \"phasecast-phase-transforms\"");
    if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1)
        throw InputError(file, "version", "expected 1");
    if (!j.contains("transforms") || !j["transforms"].is_array() || j["transforms"].empty())
        throw InputError(file, "transforms", "expected a non-empty array");
    fusion::Registration reg;
    const auto& list = j["transforms"];
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string where = "transforms[" + std::to_string(i) + "]";
        const auto& e = list[i];
        if (!e.is_object() || !e.contains("phase") || !e["phase"].is_number())
            throw InputError(file, where + ".phase", "expected a number");
        const double phase = e["phase"].get<double>();
        if (!(phase >= 0.0 && phase < 1.0)) throw InputError(file, where + ".phase", "expected a phase in [0,1)");
        if (!reg.phases.empty() && !(phase > reg.phases.back())) throw InputError(file, where + ".phase", "phases must ascend");
        dmat4 m(1.0);
        if (e.contains("referenceFromModality")) {
            const auto& rows = e["referenceFromModality"];
            std::ostringstream text;
            bool shape = rows.is_array() && rows.size() == 4;
            for (std::size_t r = 0; shape && r < 4; ++r) {
                shape = rows[r].is_array() && rows[r].size() == 4;
                for (std::size_t c = 0; shape && c < 4; ++c) {
                    shape = rows[r][c].is_number();
                    if (shape) text << rows[r][c].get<double>() << ' ';
                }
            }
            if (!shape) throw InputError(file, where + ".referenceFromModality", "expected 4 rows of 4 numbers");
            m = parseMatrix4(text.str(), file, where + ".referenceFromModality");
        } else if (e.contains("itk") && e["itk"].is_string()) {
            const auto itk = file.parent_path() / e["itk"].get<std::string>();
            std::error_code ec;
            if (!std::filesystem::is_regular_file(itk, ec))
                throw InputError(file, where + ".itk", "the transform file " + itk.string() + " does not exist");
            m = readItkTransform(itk).fixedFromMoving();
        } else {
            throw InputError(file, where, "expected \"referenceFromModality\" or \"itk\"");
        }
        reg.phases.push_back(phase);
        reg.referenceFromModality.push_back(m);
    }
    try {
        reg.validate();
    } catch (const std::invalid_argument& e) {
        throw InputError(file, "transforms", e.what());
    }
    return reg;
}

void writePhaseTransformList(const fusion::Registration& reg, const std::filesystem::path& file, Overwrite overwrite) {
    nlohmann::json j;
    j["format"] = "phasecast-phase-transforms";
    j["version"] = 1;
    j["transforms"] = nlohmann::json::array();
    for (std::size_t i = 0; i < reg.referenceFromModality.size(); ++i) {
        nlohmann::json rows = nlohmann::json::array();
        for (int r = 0; r < 4; ++r) {
            nlohmann::json row = nlohmann::json::array();
            for (int c = 0; c < 4; ++c) row.push_back(reg.referenceFromModality[i][c][r]);
            rows.push_back(row);
        }
        j["transforms"].push_back({{"phase", reg.phases[i]}, {"referenceFromModality", rows}});
    }
    const std::string text = j.dump(2) + "\n";
    writeOutputFile(file, overwrite, text);
}

}  // namespace phasecast::io
