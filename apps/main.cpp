// phasecast: a beating heart from 4D cardiac MR, GPU ray-cast in real time, with registered
// ultrasound in the same picture. Exit codes: apps/ExitCode.h.
#include "bench/Benchmark.h"
// `batch` exits with the failure class of its failed items (docs/BATCH.md).
#include "commands/Commands.h"
#include "ExitCode.h"
#include "commands/LiveCommands.h"
#include "Options.h"

#include "io/SourceSize.h"

#include <CLI/CLI.hpp>

using namespace phasecast;

int main(int argc, char** argv) {
    CLI::App cli{"phasecast: 4D cardiac MR ray-casting with registered ultrasound, in step with the heart"};
    cli.set_version_flag("--version", "phasecast " PHASECAST_VERSION);

    // Host memory for the sources of a scene, checked from their headers before any voxel is
    // read (io/SourceSize.h); the commands that load scenes take it.
    double memoryBudgetMiB = 0.0;
    const auto addMemoryBudget = [&](CLI::App* command) {
        command->add_option("--memory-budget", memoryBudgetMiB, "host memory for the data, MiB (default 3/4 of the physical memory)")
            ->check(CLI::Range(1.0, 1.0e9));
    };

    // The commands that write NIfTI files (phantom, simulate-us) take the version.
    const std::string niftiVersionHelp = "NIfTI-1 or NIfTI-2 files (default: 1, or 2 where a dimension exceeds 32767)";

    app::RenderArgs render;
    auto* renderCmd = cli.add_subcommand("render", "render phases to PNG files (headless)");
    renderCmd->add_option("input", render.input, "volume file or scene (.json); the demo when omitted");
    renderCmd->add_option("--out", render.outDir, "output folder (needed unless --movie)");
    renderCmd->add_option("--size", render.size, "picture size WxH")->capture_default_str();
    renderCmd->add_option("--phases", render.phases, "frames of the reference modality: all, ed,es, 3, 0-9, 0,5,10-12")->capture_default_str();
    renderCmd->add_option("--view", render.view, "standard view: anterior, posterior, left, right, superior, inferior")
        ->check(CLI::IsMember({"anterior", "posterior", "left", "right", "superior", "inferior"}));
    renderCmd->add_option("--layout", render.layout, "views composed into one picture: 1, 1x2, 2x2, 1+3, plane");
    auto* viewsOption = renderCmd->add_option("--views", render.views, "one picture per view: 3d,plane:N,axial,coronal,sagittal,oblique,acquired (files DIR/<view>/phase_NNN.png; plane:N as plane-N)");
    renderCmd->add_flag("--overwrite", render.overwrite, "replace existing pictures");
    renderCmd->add_option("--movie", render.movie, "write a movie (.mp4 or .avi) of whole heart cycles instead of PNGs");
    renderCmd->add_option("--cycles", render.cycles, "heart cycles in the movie")->check(CLI::Range(0.01, 1000.0))->capture_default_str();
    renderCmd->add_option("--fps", render.fps, "movie frame rate, frames timed by the heart rate (default: one frame per acquired phase, at the heart rate)")
        ->check(CLI::Range(1.0, 240.0));
    renderCmd->add_flag("--quiet", render.quiet, "no progress output");
    renderCmd->add_option("--markups", render.markups, "3D Slicer markups (.mrk.json): its lines and angles drawn with their values (repeatable)");
    renderCmd->add_option("--gpu-budget", render.gpuBudgetMiB, "GPU memory for frames in MiB; sequences over it stream (default: what the driver reports free)")
        ->check(CLI::Range(1.0, 1e7));

    app::BatchArgs batch;
    auto* batchCmd = cli.add_subcommand("batch", "render a cohort manifest (JSON or CSV), sharded, resumable (docs/BATCH.md)");
    batchCmd->add_option("cohort", batch.cohort, "cohort manifest (.json or .csv)")->required();
    batchCmd->add_option("--out", batch.outDir, "output folder: DIR/<item id>/...")->required();
    batchCmd->add_option("--shard", batch.shard, "render items I, I+N, ... (default: SLURM array task, Kubernetes completion index, or all)");
    batchCmd->add_option("--jobs", batch.jobs, "items rendered at once on this machine")->check(CLI::Range(1, 64))->capture_default_str();
    batchCmd->add_flag("--resume", batch.resume, "skip items whose done.json matches and whose outputs verify");
    batchCmd->add_flag("--summarize", batch.summarize, "merge the shards' records into DIR/summary.json; render nothing");
    batchCmd->add_flag("--quiet", batch.quiet, "no progress output");
    batchCmd->add_flag("--overwrite", batch.overwrite, "write into item folders batch did not make (replaces only files it wrote)");
    batchCmd->add_option("--item", batch.item, "render only this item, in this process (what each worker runs)");
    renderCmd->add_flag("!--no-annotations", render.annotations,
                        "no orientation marker, phase/time, ED/ES tag or legend in the pictures");
    addMemoryBudget(renderCmd);

    app::PhantomArgs phantom;
    auto* phantomCmd = cli.add_subcommand("phantom", "write the built-in beating-heart phantom");
    phantomCmd->add_option("--out", phantom.outDir, "output folder")->required();
    phantomCmd->add_option("--size", phantom.size, "voxels per axis")->check(CLI::Range(8, 512))->capture_default_str();
    phantomCmd->add_option("--phases", phantom.phases, "phases over one cycle")->check(CLI::Range(1, 256))->capture_default_str();
    phantomCmd->add_flag("--overwrite", phantom.overwrite, "replace existing files");
    phantomCmd->add_option("--nifti-version", phantom.niftiVersion, niftiVersionHelp)->check(CLI::IsMember({1, 2}));
    addMemoryBudget(phantomCmd);

    app::InfoArgs info;
    auto* infoCmd = cli.add_subcommand("info", "describe image files: geometry, frames, phases");
    infoCmd->add_option("files", info.files, "files to describe")->required();
    infoCmd->add_flag("--json", info.json, "print JSON");
    infoCmd->add_option("--calibration", info.calibration, "PLUS device-set XML or transform file (ImageToProbe)");
    infoCmd->add_option("--bpm", info.bpm, "heart rate for frame phases from timestamps")->check(CLI::Range(1.0, 400.0));
    infoCmd->add_option("--voxel", info.voxel, "I J K [FRAME]: also print the physical value of that voxel (index as stored)")
        ->expected(3, 4);

    app::ExportArgs exportArgs;
    auto* exportCmd = cli.add_subcommand("export", "write a scene as Slicer/PLUS files (.seq.nrrd, .igs.mha, .tfm) and a scene that reads them");
    exportCmd->add_option("scene", exportArgs.scene, "scene file, or an image file (opened as render opens it)")->required();
    exportCmd->add_option("--out", exportArgs.outDir, "output folder")->required();
    exportCmd->add_flag("--overwrite", exportArgs.overwrite, "replace existing files");
    exportCmd->add_option("--markups", exportArgs.markups, "3D Slicer markups (.mrk.json): lines and angles added to the scene's measurements (repeatable)");
    addMemoryBudget(exportCmd);

    app::SimulateArgs simulate;
    auto* simulateCmd = cli.add_subcommand("simulate-us", "cut simulated ultrasound planes from an MR sequence at known poses");
    simulateCmd->add_option("mr", simulate.mr, "MR volume sequence")->required();
    simulateCmd->add_option("--out", simulate.outDir, "output folder")->required();
    simulateCmd->add_option("--poses", simulate.poses, "plane poses (JSON, docs/SCENE_FORMAT.md); default: three central planes");
    simulateCmd->add_flag("!--no-speckle", simulate.speckle, "no speckle (for exact comparisons)");
    simulateCmd->add_flag("--overwrite", simulate.overwrite, "replace existing files");
    simulateCmd->add_option("--nifti-version", simulate.niftiVersion, niftiVersionHelp)->check(CLI::IsMember({1, 2}));
    addMemoryBudget(simulateCmd);

    app::LandmarkArgs landmarks;
    auto* landmarkCmd = cli.add_subcommand("landmarks", "rigid/similarity registration from MR-US landmark pairs");
    landmarkCmd->add_option("pairs", landmarks.pairs, "text file: mrX mrY mrZ usX usY usZ [fit|test] per line, an MNI .tag file (Volumes = 2: MR then US, RAS), or the MR's Slicer .mrk.json")->required();
    landmarkCmd->add_option("--out", landmarks.out, "write the transform as an ITK .tfm file (for 3D Slicer)");
    landmarkCmd->add_flag("--similarity", landmarks.similarity, "also fit one isotropic scale");
    landmarkCmd->add_option("--moving-markups", landmarks.movingMarkups, "with a Slicer .mrk.json for the MR: the ultrasound's .mrk.json (pairs by label)");
    landmarkCmd->add_option("--export-markups", landmarks.exportMarkups, "write the fitted pairs as STEM-mr.mrk.json and STEM-us.mrk.json (Slicer, LPS)");
    landmarkCmd->add_option("--export-tag", landmarks.exportTag, "write the pairs as an MNI .tag file (IBIS, MINC, CustusX; RAS)");
    landmarkCmd->add_flag("--overwrite", landmarks.overwrite, "replace an existing --out file");

    app::RegisterArgs reg;
    auto* registerCmd = cli.add_subcommand("register", "intensity-based rigid registration of an ultrasound layer to the MR, per phase");
    registerCmd->add_option("scene", reg.scene, "scene file (.json)")->required();
    registerCmd->add_option("--moving", reg.moving, "name of the plane or volume layer to register")->required();
    registerCmd->add_option("--phases", reg.phases, "keys of the moving layer: all, 3, 0-9, 0,5,10-12")->capture_default_str();
    registerCmd->add_option("--init", reg.init, "ITK transform file (MR as fixed image) to start from; default: the scene's pose");
    registerCmd->add_flag("--from-landmarks", reg.fromLandmarks, "start from the rigid fit of the scene's landmark pairs of --moving")->excludes("--init");
    registerCmd->add_option("--metric", reg.metric, "similarity metric: lc2 (MR-US), mind (MIND-SSC), nmi (same contrast)")
        ->check(CLI::IsMember({"lc2", "mind", "nmi"}))
        ->capture_default_str();
    registerCmd->add_flag("--accept-poor", reg.acceptPoor, "apply and write keys whose verdict is poor (else: nothing written, exit 6)");
    registerCmd->add_flag("--similarity", reg.similarity, "also fit one isotropic scale");
    registerCmd->add_option("--out", reg.out, "ITK transform file T.tfm (several phases: T_K.tfm each and T.phases.json)")->required();
    registerCmd->add_option("--scene-out", reg.sceneOut, "the updated scene (default: beside --out, STEM.scene.json)");
    registerCmd->add_flag("--json", reg.json, "print the per-phase results as JSON");
    registerCmd->add_flag("--overwrite", reg.overwrite, "replace existing output files");
    registerCmd->add_flag("--quiet", reg.quiet, "no progress output");

    app::RegisterBenchArgs regBench;
    auto* regBenchCmd = cli.add_subcommand("register-bench", "registration accuracy on ultrasound simulated from the ACDC MR");
    regBenchCmd->add_option("acdc", regBench.acdcDir, "folder of patientNNN/patientNNN_4d.nii.gz");
    regBenchCmd->add_option("--resect", regBench.resect, "folder of Case24-T1.nii.gz and Case24-US.nii.gz: the real MR-US pair instead");
    regBenchCmd->add_option("--starts", regBench.starts, "with --resect: seeded 3D starts")->check(CLI::Range(0, 10000))->capture_default_str();
    regBenchCmd->add_option("--planes", regBench.planes, "with --resect: resliced 2D planes")->check(CLI::Range(0, 10000))->capture_default_str();
    regBenchCmd->add_option("--coarse-starts", regBench.coarseStarts, "with --resect: multi-start offset in mm and degrees (0: none)")->check(CLI::Range(0.0, 30.0));
    regBenchCmd->add_option("--trials", regBench.trials, "seeded starts per patient")->check(CLI::Range(1, 10000))->capture_default_str();
    regBenchCmd->add_option("--patients", regBench.patients, "first N patients (0 = all)")->check(CLI::Range(0, 1000));
    regBenchCmd->add_option("--seed", regBench.seed, "first seed")->capture_default_str();
    regBenchCmd->add_option("--max-mm", regBench.maxMm, "largest start translation")->check(CLI::Range(0.0, 100.0))->capture_default_str();
    regBenchCmd->add_option("--max-degrees", regBench.maxDegrees, "largest start rotation")->check(CLI::Range(0.0, 90.0))->capture_default_str();
    regBenchCmd->add_option("--min-mm", regBench.minMm, "smallest start translation")->check(CLI::Range(0.0, 100.0));
    regBenchCmd->add_option("--min-degrees", regBench.minDegrees, "smallest start rotation")->check(CLI::Range(0.0, 90.0));
    regBenchCmd->add_option("--metric", regBench.metric, "similarity metric")->check(CLI::IsMember({"lc2", "nmi", "mind"}))->capture_default_str();
    regBenchCmd->add_option("--json", regBench.json, "write the table as JSON");
    regBenchCmd->add_flag("--verbose", regBench.verbose, "one line per trial");
    regBenchCmd->add_flag("!--no-speckle", regBench.speckle, "simulate without speckle");
    regBenchCmd->add_option("--levels", regBench.levels, "coarsening factors of the ultrasound grid, coarse to fine")
        ->capture_default_str()
        ->each([&](const std::string&) { regBench.levelsGiven = true; });
    regBenchCmd->add_option("--patch-mm", regBench.patchMm, "LC² patch width")->check(CLI::Range(2.0, 100.0))->capture_default_str();
    regBenchCmd->add_option("--bins", regBench.bins, "NMI bins per image")->check(CLI::Range(2, 1024))->capture_default_str();

    app::BenchArgs bench;
    auto* benchCmd = cli.add_subcommand("bench", "time static, beating and reupload playback");
    benchCmd->add_option("input", bench.input, "volume file or scene; the 256^3 x 20 phantom when omitted");
    benchCmd->add_option("--size", bench.size, "picture size WxH")->capture_default_str();
    benchCmd->add_option("--frames", bench.frames, "measured frames per mode")->check(CLI::Range(10, 100000))->capture_default_str();
    benchCmd->add_option("--volume", bench.volume, "phantom voxels per axis")->check(CLI::Range(16, 1024))->capture_default_str();
    benchCmd->add_option("--phases", bench.phases, "phantom phases")->check(CLI::Range(1, 256))->capture_default_str();
    benchCmd->add_option("--step", bench.step, "ray step, fraction of the finest voxel spacing")->check(CLI::Range(0.05, 4.0))->capture_default_str();
    benchCmd->add_option("--json", bench.json, "write the figures as JSON");
    benchCmd->add_option("--layout", bench.layout, "instead: the layout's cost (1, 1x2, 2x2, 1+3, plane) against the 3D view alone, and a slice view's");
    benchCmd->add_flag("--overwrite", bench.overwrite, "replace an existing --json file");
    addMemoryBudget(benchCmd);
    benchCmd->add_flag("--fused", bench.fused, "phantom only: add two ultrasound planes and a 3D ultrasound sequence");
    benchCmd->add_flag("--ceiling", bench.ceiling, "first measure the trilinear R16 fetch rate of the card");
    benchCmd->add_option("--modes", bench.modes, "modes to time, comma-separated")
        ->delimiter(',')
        ->check(CLI::IsMember(bench::benchModes()));
    benchCmd->add_flag("--shading", bench.shading, "also time static and beating with gradient shading on (shaded vs unshaded)");

    app::ViewArgs view;
    auto* viewCmd = cli.add_subcommand("view", "open the viewer");
    viewCmd->add_option("input", view.input, "volume file or scene (.json); the demo when omitted");
    viewCmd->add_option("--capture", view.capture, "write the view to this PNG after --after-frames frames and quit");
    viewCmd->add_flag("--overwrite", view.overwrite, "replace an existing --capture file");
    addMemoryBudget(viewCmd);
    viewCmd->add_option("--after-frames", view.afterFrames, "frames to render before the capture")->check(CLI::Range(1, 100000));
    viewCmd->add_option("--size", view.size, "window size WxH")->capture_default_str();
    viewCmd->add_option("--gpu-budget", view.gpuBudgetMiB, "GPU memory for frames in MiB; sequences over it stream")
        ->check(CLI::Range(1.0, 1e7));
    viewCmd->add_flag("!--no-annotations", view.annotations, "start with annotations off (key A toggles them)");
    viewCmd->add_option("--layout", view.layout, "views: 1, 1x2, 2x2, 1+3, plane (the scene's when omitted)");
    viewCmd->add_option("--script", view.script, "actions to run, e.g. \"pause; phase 0.25; opacity 1 0.5; save s.json\" (docs/USER_GUIDE.md)");

    const auto live = app::addLiveCommands(cli);  // replay, receive (OpenIGTLink)

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app::parseFailureExit(cli, e);
    }
    return app::runCommand("phasecast", [&] {
        if (renderCmd->parsed() && viewsOption->count() > 0 && render.views.empty())
            throw app::UsageError("render: --views: no view given");
        if (memoryBudgetMiB > 0.0) io::setMemoryBudgetBytes(std::uint64_t(memoryBudgetMiB * 1048576.0));
        if (renderCmd->parsed()) return app::runRender(render);
        if (phantomCmd->parsed()) return app::runPhantom(phantom);
        if (batchCmd->parsed()) return app::runBatch(batch);
        if (infoCmd->parsed()) return app::runInfo(info);
        if (exportCmd->parsed()) return app::runExport(exportArgs);
        if (benchCmd->parsed()) return app::runBench(bench);
        if (viewCmd->parsed()) return app::runView(view);
        if (simulateCmd->parsed()) return app::runSimulateUs(simulate);
        if (landmarkCmd->parsed()) return app::runLandmarks(landmarks);
        if (registerCmd->parsed()) return app::runRegister(reg);
        if (regBenchCmd->parsed()) return app::runRegisterBench(regBench);
        if (const auto code = app::runLiveCommand(*live)) return *code;
        return app::runDefault();
    });
}
