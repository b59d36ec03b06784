#include "io/scene/MeasurementMarkups.h"

#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/JsonFields.h"
#include "io/scene/MarkupFrame.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

namespace phasecast::io {

namespace {

using fusion::Measurement;
using fusion::MeasurementKind;

constexpr const char* Schema = "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#";
constexpr const char* PhaseTag = " [phase ";

std::string text(const Json& v, const std::string& key) { return markupText(v, key); }

// "LV [phase 0.35]" -> ("LV", 0.35); a name without the tag is for all phases.
std::pair<std::string, std::optional<double>> splitPhase(const std::string& name) {
    const auto at = name.rfind(PhaseTag);
    if (at == std::string::npos || name.back() != ']') return {name, std::nullopt};
    const std::string number = name.substr(at + std::string(PhaseTag).size(), name.size() - at - std::string(PhaseTag).size() - 1);
    char* end = nullptr;
    const double phase = std::strtod(number.c_str(), &end);
    if (number.empty() || end != number.c_str() + number.size()) return {name, std::nullopt};
    return {name.substr(0, at), phase};
}

// The defined control points of markup `m` in LPS mm.
std::vector<dvec3> controlPoints(const Json& m, const std::filesystem::path& file, const std::string& pointer, std::size_t wanted) {
    const MarkupFrame frame = readMarkupFrame(m, file, pointer);
    std::vector<dvec3> out;
    if (!m.contains("controlPoints")) return out;
    const std::string pointsPointer = childPointer(pointer, "controlPoints");
    const Json& points = jsonArray(m["controlPoints"], file, pointsPointer);
    if (points.size() > wanted) failAt(file, pointsPointer, "at most " + std::to_string(wanted) + " control points for a " + text(m, "type"));
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string p = childPointer(pointsPointer, i);
        const Json& cp = points[i];
        if (!cp.is_object()) failAt(file, p, "an object");
        if (text(cp, "positionStatus") == "undefined" || !cp.contains("position")) continue;
        const dvec3 x = frame.toLps(jsonVec3(cp["position"], file, childPointer(p, "position")));
        out.push_back(x);
    }
    return out;
}

Json parseBounded(const std::filesystem::path& file) {
    requireRegularFile(file);
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
    if (ec) throw InputError(file, "", "cannot read its size: " + ec.message());
    if (bytes > MaxMarkupsFileBytes) throw InputError(file, "", "a markups file of at most 16 MiB, found " + std::to_string(bytes) + " bytes");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "cannot open");
    return parseJsonText(std::string((std::istreambuf_iterator<char>(in)), {}), file);
}

}  // namespace

std::vector<Measurement> readMeasurementMarkups(const std::filesystem::path& file) {
    const Json doc = parseBounded(file);
    if (!doc.is_object() || !doc.contains("markups")) failAt(file, "/markups", "a Slicer markups file with a \"markups\" array");
    const Json& markups = jsonArray(doc["markups"], file, "/markups");
    if (markups.size() > MaxMarkupsPerFile) failAt(file, "/markups", "at most " + std::to_string(MaxMarkupsPerFile) + " markups");
    std::vector<Measurement> out;
    std::map<std::string, std::size_t> perPhase;  // base name -> index into out
    for (std::size_t i = 0; i < markups.size(); ++i) {
        const std::string p = childPointer("/markups", i);
        const Json& m = markups[i];
        if (!m.is_object()) failAt(file, p, "an object");
        const std::string type = text(m, "type");
        if (type != "Line" && type != "Angle") continue;
        const MeasurementKind kind = type == "Line" ? MeasurementKind::Distance : MeasurementKind::Angle;
        std::vector<dvec3> points = controlPoints(m, file, p, fusion::measurementPointCount(kind));
        if (points.size() != fusion::measurementPointCount(kind)) continue;  // not finished in Slicer
        std::string name = text(m, "name");
        if (name.empty()) name = type == "Line" ? "L-" + std::to_string(i + 1) : "A-" + std::to_string(i + 1);
        const auto [base, phase] = splitPhase(name);
        if (phase && !(*phase >= 0.0 && *phase < 1.0)) failAt(file, childPointer(p, "name"), "a phase in [0,1) after \"[phase \"");
        if (!phase) {
            out.push_back({name, kind, false, {{0.0, std::move(points)}}});
        } else {
            auto [at, added] = perPhase.try_emplace(base, out.size());
            if (added) out.push_back({base, kind, true, {}});
            Measurement& target = out[at->second];
            if (target.kind != kind) failAt(file, childPointer(p, "type"), "the type of the other phases of " + base);
            if (fusion::pointsAtPhase(target, *phase)) failAt(file, childPointer(p, "name"), "one markup per phase of " + base);
            fusion::setPointsAtPhase(target, *phase, std::move(points));
        }
        if (out.size() > fusion::MaxMeasurements) failAt(file, "/markups", "at most " + std::to_string(fusion::MaxMeasurements) + " measurements");
    }
    for (const Measurement& m : out) try {
            fusion::validateMeasurement(m);
        } catch (const std::invalid_argument& e) {
            throw InputError(file, "/markups", e.what());
        }
    return out;
}

void addMeasurementMarkups(fusion::Scene& scene, const std::vector<std::filesystem::path>& files) {
    for (const std::filesystem::path& file : files)
        for (Measurement& m : readMeasurementMarkups(file)) {
            for (const Measurement& there : scene.measurements)
                if (there.name == m.name) failAt(file, "/markups", "a measurement name not in the scene already, found " + m.name + " twice");
            if (scene.measurements.size() >= fusion::MaxMeasurements)
                failAt(file, "/markups", "at most " + std::to_string(fusion::MaxMeasurements) + " measurements in the scene");
            scene.measurements.push_back(std::move(m));
        }
}

namespace {

OrderedJson markup(const Measurement& m, const fusion::MeasurementPoints& set, const std::string& name,
                   const std::string& description) {
    const bool line = m.kind == MeasurementKind::Distance;
    OrderedJson j;
    j["type"] = line ? "Line" : "Angle";
    j["name"] = name;
    j["coordinateSystem"] = "LPS";
    j["coordinateUnits"] = "mm";
    j["locked"] = false;
    j["fixedNumberOfControlPoints"] = false;
    j["labelFormat"] = "%N-%d";
    j["lastUsedControlPointNumber"] = set.points.size();
    j["controlPoints"] = OrderedJson::array();
    for (std::size_t i = 0; i < set.points.size(); ++i)
        j["controlPoints"].push_back({{"id", std::to_string(i + 1)},
                                      {"label", name + "-" + std::to_string(i + 1)},
                                      {"description", description},
                                      {"position", toJson(set.points[i])},
                                      {"positionStatus", "defined"}});
    j["measurements"] = OrderedJson::array({{{"name", line ? "length" : "angle"},
                                             {"enabled", true},
                                             {"value", fusion::measurementValue(m.kind, set)},
                                             {"units", line ? "mm" : "deg"},
                                             {"printFormat", line ? "%-#4.4g%s" : "%3.1f%s"}}});
    return j;
}

// The shortest decimal that reads back as the same double ("0.35", not "0.34999999999999998").
std::string shortestDecimal(double v) {
    char text[40];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, v);
        if (std::strtod(text, nullptr) == v) break;
    }
    return text;
}

}  // namespace

std::string measurementMarkupsText(const std::vector<Measurement>& measurements) {
    OrderedJson doc;
    doc["@schema"] = Schema;
    doc["markups"] = OrderedJson::array();
    for (const Measurement& m : measurements) {
        fusion::validateMeasurement(m);
        for (const fusion::MeasurementPoints& set : m.sets)
            doc["markups"].push_back(m.perPhase ? markup(m, set, m.name + PhaseTag + shortestDecimal(set.phase) + "]",
                                                         "phase " + shortestDecimal(set.phase))
                                                : markup(m, set, m.name, ""));
    }
    return prettyJson(doc) + "\n";
}

void writeMeasurementMarkups(const std::vector<Measurement>& measurements, const std::filesystem::path& file, Overwrite overwrite) {
    writeOutputFile(file, overwrite, measurementMarkupsText(measurements));
}

}  // namespace phasecast::io
