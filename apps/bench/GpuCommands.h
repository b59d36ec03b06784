// The subcommands of phasecast-gpu (apps/bench/main.cpp), each set up beside its runner: what
// the command line gives is checked by `check` inside the parse (CLI11's usage errors, exit 2),
// then `run` does the work under runCommand's exit-code mapping (apps/ExitCode.h).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace phasecast::bench {

struct GpuCommand {
    CLI::App* app = nullptr;
    std::function<void()> check = [] {};  // throws CLI::ValidationError
    std::function<int()> run;
};

GpuCommand addBenchCommand(CLI::App& app);      // bench [FILE]: the march timed (GpuBenchCommand.cpp)
GpuCommand addRegMetricCommand(CLI::App& app);  // regmetric MR US (GpuRegMetricCommand.cpp)
GpuCommand addLiveCommand(CLI::App& app);       // live (GpuLiveCommand.cpp)

}  // namespace phasecast::bench
