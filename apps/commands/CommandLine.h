// The command line of `phasecast`: each subcommand's setup (its options, bound to arguments the
// returned Command owns) lives beside its runner in apps/commands/<Name>Command.cpp; main()
// only wires them, runs the one that was parsed and maps its exceptions through ExitCode.h.
#pragma once

#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace phasecast::app {

// A subcommand: its CLI11 node and the runner that returns its exit code when it was parsed.
struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

// Options several subcommands take, applied by main() before the parsed command runs.
struct SharedOptions {
    double memoryBudgetMiB = 0.0;  // host memory for a scene's sources (io/SourceSize.h); 0: default
};
void addMemoryBudgetOption(CLI::App& command, SharedOptions& shared);
// The commands that write NIfTI files (phantom, simulate-us) take the version.
void addNiftiVersionOption(CLI::App& command, int& niftiVersion);
// Applies the shared options (before the parsed command runs).
void applySharedOptions(const SharedOptions& shared);

Command addRenderCommand(CLI::App& cli, SharedOptions& shared);
Command addBatchCommand(CLI::App& cli);
Command addPhantomCommand(CLI::App& cli, SharedOptions& shared);
Command addInfoCommand(CLI::App& cli);
Command addExportCommand(CLI::App& cli, SharedOptions& shared);
Command addSimulateUsCommand(CLI::App& cli, SharedOptions& shared);
Command addLandmarksCommand(CLI::App& cli);
Command addRegisterCommand(CLI::App& cli);
Command addRegisterBenchCommand(CLI::App& cli);
Command addBenchCommand(CLI::App& cli, SharedOptions& shared);
Command addViewCommand(CLI::App& cli, SharedOptions& shared);
Command addReplayCommand(CLI::App& cli);   // OpenIGTLink sender (LiveCommands.h)
Command addReceiveCommand(CLI::App& cli);  // OpenIGTLink receiver (LiveCommands.h)

}  // namespace phasecast::app
