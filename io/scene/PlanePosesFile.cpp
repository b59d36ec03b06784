#include "io/scene/PlanePosesFile.h"

#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/JsonFields.h"

#include <fstream>
#include <sstream>

namespace phasecast::io {

namespace fs = std::filesystem;
using namespace fusion;

std::vector<NamedPlanePose> readPlanePoses(const fs::path& file) {
    std::error_code ec;
    if (!fs::exists(file, ec)) throw InputError(file, "", "no such file");
    requireRegularFile(file);
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const Json json = parseJsonText(text.str(), file);
    JsonObject root(json, file, "");
    const Json& planes = jsonArray(root.require("planes"), file, "/planes");
    if (planes.empty()) root.fail("planes", "expected at least one plane");
    std::vector<NamedPlanePose> out;
    for (std::size_t i = 0; i < planes.size(); ++i) {
        JsonObject o(planes[i], file, childPointer("/planes", i));
        NamedPlanePose p;
        p.name = o.string("name", "plane" + std::to_string(i + 1));
        if (p.name.empty() || p.name.find_first_of("/\\") != std::string::npos)
            o.fail("name", "expected a name usable as a file name");
        const dvec3 u = o.vec3("uAxis", p.pose.uAxis), v = o.vec3("vAxis", p.pose.vAxis);
        if (glm::length(u) == 0.0) o.fail("uAxis", "expected a non-zero direction");
        p.pose.uAxis = glm::normalize(u);
        const dvec3 vOrtho = v - p.pose.uAxis * glm::dot(v, p.pose.uAxis);
        if (glm::length(vOrtho) < 1e-6 * glm::length(v) || glm::length(v) == 0.0)
            o.fail("vAxis", "expected a direction not parallel to uAxis");
        p.pose.vAxis = glm::normalize(vOrtho);
        const std::vector<double> px = o.numbers("pixelSizeMm");
        if (!px.empty()) {
            if (px.size() != 2 || !(px[0] > 0.0 && px[1] > 0.0)) o.fail("pixelSizeMm", "expected [x, y], both > 0");
            p.pose.pixelSizeMm = dvec2(px[0], px[1]);
        }
        const std::vector<double> size = o.numbers("size");
        if (!size.empty()) {
            if (size.size() != 2 || size[0] < 1 || size[1] < 1 || size[0] > 8192 || size[1] > 8192 ||
                size[0] != std::floor(size[0]) || size[1] != std::floor(size[1]))
                o.fail("size", "expected [width, height] in pixels, 1 to 8192");
            p.pose.size = ivec2(int(size[0]), int(size[1]));
        }
        const bool hasCentre = o.has("centre"), hasOrigin = o.has("origin");
        if (hasCentre == hasOrigin) o.fail("", "expected exactly one of \"centre\" and \"origin\"");
        if (hasOrigin) {
            p.pose.origin = o.vec3("origin", dvec3(0.0));
        } else {
            const dvec3 centre = o.vec3("centre", dvec3(0.0));
            p.pose.origin = centre - p.pose.uAxis * (0.5 * (p.pose.size.x - 1) * p.pose.pixelSizeMm.x) -
                            p.pose.vAxis * (0.5 * (p.pose.size.y - 1) * p.pose.pixelSizeMm.y);
        }
        if (std::optional<JsonObject> s = o.optionalObject("sector")) {
            p.sector.enabled = s->boolean("enabled", p.sector.enabled);
            p.sector.halfAngleDegrees = s->numberIn("halfAngleDegrees", p.sector.halfAngleDegrees, 0.0, 90.0, true);
            p.sector.nearMm = s->numberIn("nearMm", p.sector.nearMm, 0.0, 1e9);
            p.sector.farMm = s->numberIn("farMm", p.sector.farMm, 0.0, 1e9, true);
            if (p.sector.farMm <= p.sector.nearMm) s->fail("farMm", "expected farMm > nearMm");
            s->rejectUnknownKeys();
        }
        o.rejectUnknownKeys();
        out.push_back(p);
    }
    root.rejectUnknownKeys();
    return out;
}

void writePlanePoses(const std::vector<NamedPlanePose>& planes, const fs::path& file, Overwrite overwrite) {
    OrderedJson list = OrderedJson::array();
    for (const NamedPlanePose& p : planes) {
        list.push_back({{"name", p.name},
                        {"origin", toJson(p.pose.origin)},
                        {"uAxis", toJson(p.pose.uAxis)},
                        {"vAxis", toJson(p.pose.vAxis)},
                        {"pixelSizeMm", {p.pose.pixelSizeMm.x, p.pose.pixelSizeMm.y}},
                        {"size", {p.pose.size.x, p.pose.size.y}},
                        {"sector",
                         {{"enabled", p.sector.enabled},
                          {"halfAngleDegrees", p.sector.halfAngleDegrees},
                          {"nearMm", p.sector.nearMm},
                          {"farMm", p.sector.farMm}}}});
    }
    const std::string text = prettyJson(OrderedJson{{"planes", list}});
    writeOutputFile(file, overwrite, text);
}

}  // namespace phasecast::io
