// phasecast phantom --out DIR [--size N] [--phases P] [--nifti-version 1|2]: the built-in beating-heart phantom as a
// 4D NIfTI (DIR/mr.nii.gz) with simulated ultrasound of it (two plane sequences, a 3D sequence
// with its per-phase registration), their ground-truth poses and DIR/scene.json tying them.
#include "Commands.h"
#include "commands/CommandLine.h"

#include "ConsoleProgress.h"

#include "io/InputError.h"
#include "io/nifti/NiftiWriter.h"
#include "io/scene/PhantomScene.h"
#include "io/SourceSize.h"

#include "Options.h"

#include <cstdio>

#include <CLI/CLI.hpp>

#include <memory>

namespace phasecast::app {

int runPhantom(const PhantomArgs& args) {
    // Refused at once, before a voxel is made: the frames, and a second interleaved copy while
    // the NIfTI writer runs; and never a file larger than phasecast itself reads back.
    const std::uint64_t voxelBytes = std::uint64_t(args.size) * args.size * args.size * 2u * std::uint64_t(args.phases);
    if (voxelBytes > io::MaxImageBytes)
        throw UsageError("phantom: " + std::to_string(args.size) + "^3 voxels x " + std::to_string(args.phases) +
                         " phases of uint16 would need " + std::to_string(voxelBytes >> 20) + " MiB; phasecast reads images up to " +
                         std::to_string(io::MaxImageBytes >> 20) + " MiB (choose a smaller --size or fewer --phases)");
    io::checkMemoryBudget(2 * voxelBytes, args.outDir / "mr.nii.gz", "--size/--phases",
                          "the phantom (" + std::to_string(voxelBytes >> 20) + " MiB of uint16 voxels, twice while written) needs");
    ConsoleProgress progress;
    io::PhantomSceneOptions o;
    o.overwrite = args.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    o.mr.size = args.size;
    o.mr.phases = args.phases;
    o.niftiVersion = io::niftiVersionFromNumber(args.niftiVersion);
    const io::PhantomSceneFiles files = io::writePhantomScene(args.outDir, o, std::ref(progress));
    progress.finish();
    std::printf("wrote the phantom (%d^3 voxels, %d phases, uint16) and simulated ultrasound:\n  %s\n  %s\n  %s\n  %s\n  %s\n  %s\n",
                args.size, args.phases, files.scene.string().c_str(), files.mr.string().c_str(),
                files.apical.string().c_str(), files.shortAxis.string().c_str(), files.volume.string().c_str(),
                files.poses.string().c_str());
    return 0;
}

Command addPhantomCommand(CLI::App& cli, SharedOptions& shared) {
    auto args = std::make_shared<PhantomArgs>();
    PhantomArgs& a = *args;
    auto* cmd = cli.add_subcommand("phantom", "write the built-in beating-heart phantom");
    cmd->add_option("--out", a.outDir, "output folder")->required();
    cmd->add_option("--size", a.size, "voxels per axis")->check(CLI::Range(8, 512))->capture_default_str();
    cmd->add_option("--phases", a.phases, "phases over one cycle")->check(CLI::Range(1, 256))->capture_default_str();
    cmd->add_flag("--overwrite", a.overwrite, "replace existing files");
    addNiftiVersionOption(*cmd, a.niftiVersion);
    addMemoryBudgetOption(*cmd, shared);
    return {cmd, [args] { return runPhantom(*args); }};
}

}  // namespace phasecast::app
