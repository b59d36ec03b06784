// phasecast bench [FILE|SCENE] [--size WxH] [--frames N] [--modes M,..] [--ceiling] [--json FILE]:
// frame times of static, beating and reupload playback on the same data and view, the samples
// they take and the card's fetch ceiling (see apps/bench/Benchmark.h).
#include "Commands.h"
#include "commands/CommandLine.h"

#include "ConsoleProgress.h"
#include "render/SceneFit.h"
#include "Options.h"
#include "SceneLoading.h"

#include "bench/BenchScenes.h"
#include "bench/Benchmark.h"
#include "bench/LayoutBench.h"
#include "io/SourceSize.h"
#include "io/output/OutputFile.h"
#include "render/GlContext.h"

#include <cstdio>
#include <fstream>
#include <optional>

#include <CLI/CLI.hpp>

#include <memory>

namespace phasecast::app {

int runBench(const BenchArgs& args) {
    const io::Overwrite overwrite = args.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    if (!args.json.empty()) io::checkOutputTarget(args.json, overwrite);  // before minutes of timing
    bench::BenchOptions o;
    o.size = parseSize(args.size);
    o.frames = args.frames;
    o.ceiling = args.ceiling;
    if (!args.modes.empty()) o.modes = args.modes;
    if (args.shading) o.addShadedModes();
    ConsoleProgress progress;
    if (args.input.empty())  // the phantom is built in memory: bounded before it is
        io::checkMemoryBudget(std::uint64_t(args.volume) * args.volume * args.volume * 2u * std::uint64_t(args.phases),
                              "phantom", "--volume/--phases", "the phantom's uint16 voxels need");
    // Without a file: the phantom built in memory (as phasecast-gpu does), optionally fused.
    fusion::Scene scene = args.input.empty() ? bench::phantomMrScene(args.volume, args.phases)
                                             : loadScene(args.input, std::ref(progress));
    if (args.input.empty() && args.fused) scene = bench::withPhantomUltrasound(std::move(scene));
    progress.finish();
    scene.render.stepScale = args.step;
    std::optional<fusion::LayoutKind> layout;
    if (!args.layout.empty() && !(layout = fusion::parseLayout(args.layout)))
        throw UsageError("bench: --layout expects 1, 1x2, 2x2, 1+3, plane or cardiac, got '" + args.layout + "'");
    auto context = render::HeadlessContext::create();
    render::requireGl45();
    std::printf("GL_RENDERER %s\n", render::glRendererString().c_str());
    render::checkSceneFitsGpu(scene);
    if (layout) {
        const bench::LayoutCost cost = bench::runLayoutBenchmark(scene, *layout, o.size, o.frames);
        std::printf("%s", cost.table().c_str());
        if (!args.json.empty())
            io::writeOutputFile(args.json, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No, cost.toJson().dump(2) + "\n");
        return 0;
    }
    bench::BenchReport report = bench::runBenchmark(scene, o);
    report.context = context->description();
    std::printf("%s", report.table().c_str());
    if (!args.json.empty())
        io::writeOutputFile(args.json, overwrite, report.toJson().dump(2) + "\n");
    return 0;
}

Command addBenchCommand(CLI::App& cli, SharedOptions& shared) {
    auto args = std::make_shared<BenchArgs>();
    BenchArgs& a = *args;
    auto* cmd = cli.add_subcommand("bench", "time static, beating and reupload playback");
    cmd->add_option("input", a.input, "volume file or scene; the 256^3 x 20 phantom when omitted");
    cmd->add_option("--size", a.size, "picture size WxH")->capture_default_str();
    cmd->add_option("--frames", a.frames, "measured frames per mode")->check(CLI::Range(10, 100000))->capture_default_str();
    cmd->add_option("--volume", a.volume, "phantom voxels per axis")->check(CLI::Range(16, 1024))->capture_default_str();
    cmd->add_option("--phases", a.phases, "phantom phases")->check(CLI::Range(1, 256))->capture_default_str();
    cmd->add_option("--step", a.step, "ray step, fraction of the finest voxel spacing")->check(CLI::Range(0.05, 4.0))->capture_default_str();
    cmd->add_option("--json", a.json, "write the figures as JSON");
    cmd->add_option("--layout", a.layout, "instead: the layout's cost (1, 1x2, 2x2, 1+3, plane, cardiac) against the 3D view alone, and a slice view's");
    cmd->add_flag("--overwrite", a.overwrite, "replace an existing --json file");
    addMemoryBudgetOption(*cmd, shared);
    cmd->add_flag("--fused", a.fused, "phantom only: add two ultrasound planes and a 3D ultrasound sequence");
    cmd->add_flag("--ceiling", a.ceiling, "first measure the trilinear R16 fetch rate of the card");
    cmd->add_option("--modes", a.modes, "modes to time, comma-separated")
        ->delimiter(',')
        ->check(CLI::IsMember(bench::benchModes()));
    cmd->add_flag("--shading", a.shading, "also time static and beating with gradient shading on (shaded vs unshaded)");
    return {cmd, [args] { return runBench(*args); }};
}

}  // namespace phasecast::app
