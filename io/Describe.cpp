#include "io/Describe.h"

#include "io/InputError.h"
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
    j["cycleMs"] = s.cycleMs > 0.0 ? nlohmann::json(s.cycleMs) : nlohmann::json(nullptr);
    j["cycleAssumed"] = s.cycleAssumed;
    j["framePhases"] = s.framePhases;
    j["phaseSource"] = phaseSourceName(s.phaseSource);
    j["endDiastoleFrame"] = s.endDiastoleFrame >= 0 ? nlohmann::json(s.endDiastoleFrame) : nlohmann::json(nullptr);
    j["endSystoleFrame"] = s.endSystoleFrame >= 0 ? nlohmann::json(s.endSystoleFrame) : nlohmann::json(nullptr);
    j["readingPath"] = s.readReport.path;
    j["sopClassUid"] = s.readReport.sopClassUid.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.readReport.sopClassUid);
    j["notes"] = s.readReport.notes;
    return j;
}

// The physical value of each component of one voxel, as `info --voxel` prints it.
nlohmann::json describeVoxel(const VolumeSequence& s, const std::vector<long long>& v, const std::filesystem::path& file) {
    const ivec3 d = s.geometry.dims;
    const long long frame = v.size() > 3 ? v[3] : 0;
    if (v.size() < 3 || v.size() > 4 || v[0] < 0 || v[0] >= d.x || v[1] < 0 || v[1] >= d.y || v[2] < 0 || v[2] >= d.z || frame < 0 ||
        frame >= (long long)s.frameCount())
        throw InputError(file, "--voxel", "the index lies outside the grid of " + std::to_string(d.x) + " x " + std::to_string(d.y) +
                                              " x " + std::to_string(d.z) + " voxels x " + std::to_string(s.frameCount()) + " frame(s)");
    const std::size_t index = (std::size_t(v[2]) * std::size_t(d.y) + std::size_t(v[1])) * std::size_t(d.x) + std::size_t(v[0]);
    nlohmann::json values = nlohmann::json::array();
    for (int c = 0; c < s.components; ++c) values.push_back(s.value(std::size_t(frame), index, c));
    return {{"index", {v[0], v[1], v[2]}}, {"frame", frame}, {"values", values}};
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

nlohmann::json describe(const std::filesystem::path& file, const TrackedSequenceOptions& options, const std::vector<long long>& voxel) {
    nlohmann::json j;
    j["infoVersion"] = 1;
    j["file"] = file.string();
    j["format"] = volumeFormatOf(file);
    if (isTrackedSequenceName(file)) {
        const TrackedSequence t = readTrackedSequence(file, options);
        j.update(describeSequence(t.images));
        j["tracked"] = describeTracking(t);
        if (!voxel.empty()) j["voxel"] = describeVoxel(t.images, voxel, file);
    } else {
        const VolumeSequence s = readVolumeSequence(file);
        j.update(describeSequence(s));
        if (!voxel.empty()) j["voxel"] = describeVoxel(s, voxel, file);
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
    if (j.contains("cycleMs") && !j["cycleMs"].is_null())
        out << "  cycle        " << j["cycleMs"].get<double>() << " ms"
            << (j.value("cycleAssumed", false) ? "  (the clip taken as one cycle: no heart rate, nominal interval, trigger times or R waves in the file)" : "")
            << "\n";
    out << "  phases       " << numbers(j["framePhases"], 2) << "  (" << j.value("phaseSource", std::string()) << ")\n";
    if (!j["endDiastoleFrame"].is_null())
        out << "  ED / ES      frame " << j["endDiastoleFrame"].get<int>() << " / " << j["endSystoleFrame"].dump() << "\n";
    if (!j.value("readingPath", std::string()).empty()) out << "  read as      " << j["readingPath"].get<std::string>() << "\n";
    if (j.contains("sopClassUid") && j["sopClassUid"].is_string()) out << "  SOP class    " << j["sopClassUid"].get<std::string>() << "\n";
    if (j.contains("notes"))
        for (const auto& note : j["notes"]) out << "  note         " << note.get<std::string>() << "\n";
    if (j.contains("voxel"))
        out << "  voxel        " << numbers(j["voxel"]["index"]) << " frame " << j["voxel"]["frame"].get<long long>() << ": "
            << numbers(j["voxel"]["values"], 6) << "\n";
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
