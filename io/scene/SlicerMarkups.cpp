#include "io/scene/SlicerMarkups.h"

#include "io/InputError.h"
#include "io/JsonFields.h"
#include "io/scene/MarkupFrame.h"

#include <unordered_map>

namespace phasecast::io {

namespace {

constexpr const char* Schema = "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#";
// A control point's "description" (Slicer shows it in the Markups module's point table) that
// marks a pair held out of the fit: the target the TRE is measured on.
constexpr const char* HeldOutTarget = "held-out target";

std::string text(const Json& v, const std::string& key) { return markupText(v, key); }

MarkupList readList(const Json& m, const std::filesystem::path& file, const std::string& pointer) {
    MarkupList out;
    out.name = text(m, "name");
    const MarkupFrame frame = readMarkupFrame(m, file, pointer);
    if (!m.contains("controlPoints")) return out;
    const std::string pointsPointer = childPointer(pointer, "controlPoints");
    const Json& points = jsonArray(m["controlPoints"], file, pointsPointer);
    if (points.size() > MaxLandmarkPoints)
        failAt(file, pointsPointer, "at most " + std::to_string(MaxLandmarkPoints) + " control points, found " + std::to_string(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string p = childPointer(pointsPointer, i);
        const Json& cp = points[i];
        if (!cp.is_object()) failAt(file, p, "an object");
        // Slicer keeps placeholders for points not placed yet: they have no position to use.
        const std::string status = text(cp, "positionStatus");
        if (status == "undefined" || !cp.contains("position")) continue;
        const dvec3 x = frame.toLps(jsonVec3(cp["position"], file, childPointer(p, "position")));
        out.points.push_back({text(cp, "label"), x, text(cp, "description") == HeldOutTarget});
    }
    return out;
}

}  // namespace

std::vector<MarkupList> readSlicerMarkups(const std::filesystem::path& file) { return parseSlicerMarkups(readLandmarkFileText(file), file); }

std::vector<MarkupList> parseSlicerMarkups(const std::string& body, const std::filesystem::path& file) {
    const Json doc = parseJsonText(body, file);
    if (!doc.is_object() || !doc.contains("markups")) failAt(file, "/markups", "a Slicer markups file with a \"markups\" array");
    const Json& markups = jsonArray(doc["markups"], file, "/markups");
    std::vector<MarkupList> out;
    std::size_t points = 0;
    for (std::size_t i = 0; i < markups.size(); ++i) {
        const std::string p = childPointer("/markups", i);
        if (!markups[i].is_object()) failAt(file, p, "an object");
        if (text(markups[i], "type") != "Fiducial") continue;
        out.push_back(readList(markups[i], file, p));
        points += out.back().points.size();
        if (points > MaxLandmarkPoints)
            failAt(file, p, "the point lists hold more than " + std::to_string(MaxLandmarkPoints) + " control points together");
    }
    return out;
}

void writeSlicerMarkups(const std::vector<MarkupList>& lists, const std::filesystem::path& file, Overwrite overwrite) {
    OrderedJson doc;
    doc["@schema"] = Schema;
    doc["markups"] = OrderedJson::array();
    for (const MarkupList& l : lists) {
        OrderedJson m;
        m["type"] = "Fiducial";
        m["name"] = l.name;
        m["coordinateSystem"] = "LPS";
        m["coordinateUnits"] = "mm";
        m["controlPoints"] = OrderedJson::array();
        for (std::size_t i = 0; i < l.points.size(); ++i)
            m["controlPoints"].push_back({{"id", std::to_string(i + 1)},
                                          {"label", l.points[i].label},
                                          {"description", l.points[i].target ? HeldOutTarget : ""},
                                          {"position", toJson(l.points[i].lps)},
                                          {"positionStatus", "defined"}});
        doc["markups"].push_back(m);
    }
    const std::string body = prettyJson(doc) + "\n";
    writeOutputFile(file, overwrite, body);
}

LandmarkFile pairByLabel(const MarkupList& reference, const MarkupList& moving, const std::filesystem::path& movingFile) {
    LandmarkFile out;
    // By label through an index: a scan per point was quadratic (minutes for large lists).
    std::unordered_map<std::string, std::vector<const MarkupPoint*>> byLabel;
    for (const MarkupPoint& m : moving.points) byLabel[m.label].push_back(&m);
    for (const MarkupPoint& r : reference.points) {
        const auto it = byLabel.find(r.label);
        if (it == byLabel.end()) throw InputError(movingFile, "label " + r.label, "no point with this label (points pair by label)");
        if (it->second.size() > 1) throw InputError(movingFile, "label " + r.label, "appears twice");
        const MarkupPoint* match = it->second.front();
        fusion::LandmarkPairs& pairs = r.target ? out.heldOut : out.fit;
        pairs.a.push_back(r.lps);
        pairs.b.push_back(match->lps);
    }
    return out;
}

}  // namespace phasecast::io
