// phasecast info FILE... [--json] [--calibration XML] [--bpm N] [--voxel I J K [F]]: what each file holds, where it
// sits in the LPS world and where its frame phases came from (io/Describe.h; docs/FILE_FORMATS.md).
#include "Commands.h"
#include "commands/CommandLine.h"

#include "io/Describe.h"

#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include <memory>

namespace phasecast::app {

int runInfo(const InfoArgs& args) {
    io::TrackedSequenceOptions options;
    options.calibration = args.calibration;
    options.heartRateBpm = args.bpm;
    nlohmann::json all = nlohmann::json::array();
    for (const auto& f : args.files) all.push_back(io::describe(f, options, args.voxel));
    if (args.json) {
        std::cout << all.dump(2) << "\n";
        return 0;
    }
    for (const auto& j : all) std::cout << io::describeText(j) << "\n";
    return 0;
}

Command addInfoCommand(CLI::App& cli) {
    auto args = std::make_shared<InfoArgs>();
    InfoArgs& a = *args;
    auto* cmd = cli.add_subcommand("info", "describe image files: geometry, frames, phases");
    cmd->add_option("files", a.files, "files to describe")->required();
    cmd->add_flag("--json", a.json, "print JSON");
    cmd->add_option("--calibration", a.calibration, "PLUS device-set XML or transform file (ImageToProbe)");
    cmd->add_option("--bpm", a.bpm, "heart rate for frame phases from timestamps")->check(CLI::Range(1.0, 400.0));
    cmd->add_option("--voxel", a.voxel, "I J K [FRAME]: also print the physical value of that voxel (index as stored)")
        ->expected(3, 4);
    return {cmd, [args] { return runInfo(*args); }};
}

}  // namespace phasecast::app
