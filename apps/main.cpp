// phasecast: a beating heart from 4D cardiac MR, GPU ray-cast in real time, with registered
// ultrasound in the same picture. Each subcommand's setup and runner: apps/commands
// (CommandLine.h). Exit codes: apps/ExitCode.h; `batch` exits with the failure class of its
// failed items (docs/BATCH.md).
#include "ExitCode.h"
#include "commands/CommandLine.h"
#include "commands/Commands.h"

#include <CLI/CLI.hpp>

#include <vector>

using namespace phasecast;

int main(int argc, char** argv) {
    CLI::App cli{"phasecast: 4D cardiac MR ray-casting with registered ultrasound, in step with the heart"};
    cli.set_version_flag("--version", "phasecast " PHASECAST_VERSION);

    app::SharedOptions shared;
    // In the order `phasecast --help` lists them.
    const std::vector<app::Command> commands = {
        app::addRenderCommand(cli, shared),
        app::addBatchCommand(cli),
        app::addPhantomCommand(cli, shared),
        app::addInfoCommand(cli),
        app::addExportCommand(cli, shared),
        app::addSimulateUsCommand(cli, shared),
        app::addLandmarksCommand(cli),
        app::addRegisterCommand(cli),
        app::addRegisterBenchCommand(cli),
        app::addBenchCommand(cli, shared),
        app::addViewCommand(cli, shared),
        app::addReplayCommand(cli),
        app::addReceiveCommand(cli),
    };

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app::parseFailureExit(cli, e);
    }
    return app::runCommand("phasecast", [&] {
        app::applySharedOptions(shared);
        for (const app::Command& command : commands)
            if (command.app->parsed()) return command.run();
        return app::runDefault();  // no subcommand: the viewer on the demo, or headless PNGs
    });
}
