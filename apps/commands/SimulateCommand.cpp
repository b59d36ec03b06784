// phasecast simulate-us MR --out DIR [--poses FILE] [--no-speckle] [--nifti-version 1|2]: ultrasound planes cut from
// a real MR sequence at known poses (ground truth for alignment), with a scene tying them.
#include "Commands.h"
#include "commands/CommandLine.h"

#include "ConsoleProgress.h"

#include "io/InputError.h"
#include "io/nifti/NiftiWriter.h"
#include "io/scene/PhantomScene.h"
#include "io/scene/PlanePosesFile.h"
#include "io/output/InputRegistry.h"

#include <cstdio>

#include <CLI/CLI.hpp>

#include <memory>

namespace phasecast::app {

int runSimulateUs(const SimulateArgs& args) {
    const io::Overwrite overwrite = args.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    // The MR and the poses are inputs: no output of this command may replace them.
    io::registerInput(args.mr);
    io::registerInput(args.poses);
    io::makeOutputFolder(args.outDir);
    io::checkOutputTarget(args.outDir / "scene.json", overwrite);  // before the MR is read
    std::vector<io::NamedPlanePose> poses;
    if (!args.poses.empty()) poses = io::readPlanePoses(args.poses);
    fusion::SpeckleOptions speckle;
    speckle.enabled = args.speckle;
    ConsoleProgress progress;
    const io::SimulatedUltrasoundFiles files =
        io::simulateUltrasoundFromFile(args.mr, poses, args.outDir, speckle, std::ref(progress), overwrite,
                                       io::niftiVersionFromNumber(args.niftiVersion));
    progress.finish();
    std::printf("wrote %zu simulated plane sequence(s), their poses (%s) and %s\n", files.planes.size(),
                files.poses.string().c_str(), files.scene.string().c_str());
    return 0;
}

Command addSimulateUsCommand(CLI::App& cli, SharedOptions& shared) {
    auto args = std::make_shared<SimulateArgs>();
    SimulateArgs& a = *args;
    auto* cmd = cli.add_subcommand("simulate-us", "cut simulated ultrasound planes from an MR sequence at known poses");
    cmd->add_option("mr", a.mr, "MR volume sequence")->required();
    cmd->add_option("--out", a.outDir, "output folder")->required();
    cmd->add_option("--poses", a.poses, "plane poses (JSON, docs/SCENE_FORMAT.md); default: three central planes");
    cmd->add_flag("!--no-speckle", a.speckle, "no speckle (for exact comparisons)");
    cmd->add_flag("--overwrite", a.overwrite, "replace existing files");
    addNiftiVersionOption(*cmd, a.niftiVersion);
    addMemoryBudgetOption(*cmd, shared);
    return {cmd, [args] { return runSimulateUs(*args); }};
}

}  // namespace phasecast::app
