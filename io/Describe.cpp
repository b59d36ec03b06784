#include "io/Describe.h"

#include "io/VolumeReader.h"

#include <cstdio>
#include <sstream>

namespace phasecast::io {

using namespace fusion;

namespace {

nlohmann::json vec(const dvec3& v) { return {v.x, v.y, v.z}; }

nlohmann::json describeSequence(const VolumeSequence& s) {
    const VolumeGeometry& g = s.geometry;
    nlohmann::json j;
    j["dims"] = {g.dims.x, g.dims.y, g.dims.z};
    j["frames"] = s.frameCount();
    j["components"] = s.components;
    j["scalarType"] = scalarTypeName(s.scalarType);
    j["rescale"] = {{"slope", s.rescaleSlope}, {"intercept", s.rescaleIntercept}};
    const auto [lo, hi] = s.valueRange();
    j["valueRange"] = {lo, hi};
    j["spacing"] = vec(g.spacing);
    j["origin"] = vec(g.origin);
    // Row r, column c: component r (L, P, S) of index axis c.
    j["direction"] = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) j["direction"].push_back({g.direction[0][r], g.direction[1][r], g.direction[2][r]});
    const auto [bmin, bmax] = g.worldBounds();
    j["worldBounds"] = {{"min", vec(bmin)}, {"max", vec(bmax)}};
    j["frameTimeMs"] = s.frameTimeMs > 0.0 ? nlohmann::json(s.frameTimeMs) : nlohmann::json(nullptr);
    j["framePhases"] = s.framePhases;
    j["phaseSource"] = phaseSourceName(s.phaseSource);
    j["endDiastoleFrame"] = s.endDiastoleFrame >= 0 ? nlohmann::json(s.endDiastoleFrame) : nlohmann::json(nullptr);
    j["endSystoleFrame"] = s.endSystoleFrame >= 0 ? nlohmann::json(s.endSystoleFrame) : nlohmann::json(nullptr);
    return j;
}

nlohmann::json describeTracking(const TrackedSequence& t) {
    nlohmann::json j;
    std::size_t imageOk = 0;
    for (const auto& f : t.frames) imageOk += f.imageOk ? 1 : 0;
    j["imageOkFrames"] = imageOk;
    j["transforms"] = nlohmann::json::array();
    for (const std::string& name : t.transformNames()) {
        nlohmann::json e{{"name", name}};
        if (t.staticTransforms.count(name)) {
            e["static"] = true;
            e["okFrames"] = t.frames.size();
        } else {
            std::size_t ok = 0;
            for (const auto& f : t.frames) {
                const auto it = f.transforms.find(name);
                ok += it != f.transforms.end() && it->second.ok ? 1 : 0;
            }
            e["static"] = false;
            e["okFrames"] = ok;
        }
        j["transforms"].push_back(e);
    }
    nlohmann::json worlds = nlohmann::json::object();
    for (const char* world : {"Probe", "Tracker", "Reference"}) {
        if (!t.frames.empty() && t.transform(0, "Image", world)) worlds[world] = t.okFrameCount(world);
    }
    j["okFramesImageTo"] = worlds;  // frames whose whole chain Image -> world is OK
    if (!t.frames.empty())
        j["timestampsSeconds"] = {t.frames.front().timestampSeconds, t.frames.back().timestampSeconds};
    return j;
}

std::string numbers(const nlohmann::json& a, int precision = 4) {
    std::ostringstream out;
    char buf[48];
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].is_number_integer()) std::snprintf(buf, sizeof buf, "%lld", a[i].get<long long>());
        else if (a[i].is_number()) std::snprintf(buf, sizeof buf, "%.*g", precision + 2, a[i].get<double>());
        else std::snprintf(buf, sizeof buf, "%s", a[i].dump().c_str());
        out << (i ? " " : "") << buf;
    }
    return out.str();
}

}  // namespace

nlohmann::json describe(const std::filesystem::path& file, const TrackedSequenceOptions& options) {
    nlohmann::json j;
    j["infoVersion"] = 1;
    j["file"] = file.string();
    j["format"] = volumeFormatOf(file);
    if (isTrackedSequenceName(file)) {
        const TrackedSequence t = readTrackedSequence(file, options);
        j.update(describeSequence(t.images));
        j["tracked"] = describeTracking(t);
    } else {
        j.update(describeSequence(readVolumeSequence(file)));
    }
    return j;
}

std::string describeText(const nlohmann::json& j) {
    std::ostringstream out;
    out << j.value("file", std::string()) << "\n";
    out << "  format       " << j.value("format", std::string()) << "\n";
    out << "  size         " << numbers(j["dims"]) << " voxels x " << j.value("frames", 0) << " frame(s), "
        << j.value("components", 1) << " component(s), " << j.value("scalarType", std::string()) << "\n";
    out << "  values       " << numbers(j["valueRange"]) << "  (rescale slope " << j["rescale"].value("slope", 1.0)
        << ", intercept " << j["rescale"].value("intercept", 0.0) << ")\n";
    out << "  spacing      " << numbers(j["spacing"]) << " mm\n";
    out << "  origin       " << numbers(j["origin"]) << " mm (LPS)\n";
    for (int r = 0; r < 3; ++r) out << (r == 0 ? "  direction    " : "               ") << numbers(j["direction"][r]) << "\n";
    out << "  bounds       " << numbers(j["worldBounds"]["min"]) << "  to  " << numbers(j["worldBounds"]["max"]) << " mm\n";
    if (!j["frameTimeMs"].is_null()) out << "  frame time   " << j["frameTimeMs"].get<double>() << " ms\n";
    out << "  phases       " << numbers(j["framePhases"], 2) << "  (" << j.value("phaseSource", std::string()) << ")\n";
    if (!j["endDiastoleFrame"].is_null())
        out << "  ED / ES      frame " << j["endDiastoleFrame"].get<int>() << " / " << j["endSystoleFrame"].dump() << "\n";
    if (j.contains("tracked")) {
        const auto& t = j["tracked"];
        out << "  tracking     " << t.value("imageOkFrames", 0) << " of " << j.value("frames", 0) << " images OK\n";
        for (const auto& e : t["transforms"])
            out << "    " << e.value("name", std::string()) << (e.value("static", false) ? " (static)" : "") << ": "
                << e.value("okFrames", 0) << " frames OK\n";
        for (const auto& [world, n] : t["okFramesImageTo"].items())
            out << "    Image -> " << world << ": " << n.get<int>() << " frames with every transform OK\n";
    }
    return out.str();
}

}  // namespace phasecast::io
