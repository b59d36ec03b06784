// phasecast info FILE... [--json]: what each file holds and where it sits in the world.
#include "Commands.h"

#include "io/VolumeReader.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace phasecast::app {

namespace {
nlohmann::json describeSequence(const std::string& file, const fusion::VolumeSequence& s) {
    const auto& g = s.geometry;
    const auto [lo, hi] = s.valueRange();
    const auto [blo, bhi] = g.worldBounds();
    nlohmann::json j;
    j["file"] = file;
    j["format"] = io::volumeFormatOf(file);
    j["dims"] = {g.dims.x, g.dims.y, g.dims.z};
    j["frames"] = s.frameCount();
    j["components"] = s.components;
    j["scalarType"] = fusion::scalarTypeName(s.scalarType);
    j["valueRange"] = {lo, hi};
    j["spacing"] = {g.spacing.x, g.spacing.y, g.spacing.z};
    j["origin"] = {g.origin.x, g.origin.y, g.origin.z};
    j["direction"] = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) j["direction"].push_back({g.direction[0][r], g.direction[1][r], g.direction[2][r]});
    j["worldBounds"] = {{blo.x, blo.y, blo.z}, {bhi.x, bhi.y, bhi.z}};
    j["framePhases"] = s.framePhases;
    j["phaseSource"] = fusion::phaseSourceName(s.phaseSource);
    if (s.frameTimeMs > 0) j["frameTimeMs"] = s.frameTimeMs;
    if (s.endDiastoleFrame >= 0) j["endDiastoleFrame"] = s.endDiastoleFrame;
    if (s.endSystoleFrame >= 0) j["endSystoleFrame"] = s.endSystoleFrame;
    return j;
}
}  // namespace

int runInfo(const InfoArgs& args) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& f : args.files) all.push_back(describeSequence(f, io::readVolumeSequence(f)));
    if (args.json) {
        std::cout << all.dump(2) << "\n";
        return 0;
    }
    for (const auto& j : all) {
        std::printf("%s\n", j["file"].get<std::string>().c_str());
        for (const auto& [key, value] : j.items())
            if (key != "file" && key != "framePhases") std::printf("  %-18s %s\n", key.c_str(), value.dump().c_str());
        std::printf("  %-18s %zu phases, %s\n", "framePhases", j["framePhases"].size(), j["phaseSource"].get<std::string>().c_str());
    }
    return 0;
}

}  // namespace phasecast::app
