#include "commands/CommandLine.h"

#include "io/SourceSize.h"

#include <CLI/CLI.hpp>

#include <cstdint>

namespace phasecast::app {

void addMemoryBudgetOption(CLI::App& command, SharedOptions& shared) {
    command.add_option("--memory-budget", shared.memoryBudgetMiB, "host memory for the data, MiB (default 3/4 of the physical memory)")
        ->check(CLI::Range(1.0, 1.0e9));
}

void addNiftiVersionOption(CLI::App& command, int& niftiVersion) {
    command.add_option("--nifti-version", niftiVersion, "NIfTI-1 or NIfTI-2 files (default: 1, or 2 where a dimension exceeds 32767)")
        ->check(CLI::IsMember({1, 2}));
}

void applySharedOptions(const SharedOptions& shared) {
    if (shared.memoryBudgetMiB > 0.0) io::setMemoryBudgetBytes(std::uint64_t(shared.memoryBudgetMiB * 1048576.0));
}

}  // namespace phasecast::app
