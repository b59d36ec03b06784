// phasecast bench [FILE|SCENE] [--size WxH] [--frames N] [--modes M,..] [--ceiling] [--json FILE]:
// frame times of static, beating and reupload playback on the same data and view, the samples
// they take and the card's fetch ceiling (see apps/bench/Benchmark.h).
#include "Commands.h"

#include "ConsoleProgress.h"
#include "Options.h"
#include "SceneLoading.h"

#include "bench/BenchScenes.h"
#include "bench/Benchmark.h"
#include "bench/LayoutBench.h"
#include "io/AtomicFile.h"
#include "render/GlContext.h"

#include <cstdio>
#include <fstream>
#include <optional>

namespace phasecast::app {

int runBench(const BenchArgs& args) {
    bench::BenchOptions o;
    o.size = parseSize(args.size);
    o.frames = args.frames;
    o.ceiling = args.ceiling;
    if (!args.modes.empty()) o.modes = args.modes;
    if (args.shading) o.addShadedModes();
    ConsoleProgress progress;
    // Without a file: the phantom built in memory (as phasecast-gpu does), optionally fused.
    fusion::Scene scene = args.input.empty() ? bench::phantomMrScene(args.volume, args.phases)
                                             : loadScene(args.input, std::ref(progress));
    if (args.input.empty() && args.fused) scene = bench::withPhantomUltrasound(std::move(scene));
    progress.finish();
    scene.render.stepScale = args.step;
    std::optional<fusion::LayoutKind> layout;
    if (!args.layout.empty() && !(layout = fusion::parseLayout(args.layout)))
        throw UsageError("bench: --layout expects 1, 1x2, 2x2, 1+3 or plane, got '" + args.layout + "'");
    auto context = render::HeadlessContext::create();
    render::requireGl45();
    std::printf("GL_RENDERER %s\n", render::glRendererString().c_str());
    if (layout) {
        const bench::LayoutCost cost = bench::runLayoutBenchmark(scene, *layout, o.size, o.frames);
        std::printf("%s", cost.table().c_str());
        if (!args.json.empty())
            io::writeAtomically(args.json, io::Overwrite::Yes, [&](const std::filesystem::path& tmp) {
                std::ofstream(tmp) << cost.toJson().dump(2) << "\n";
            });
        return 0;
    }
    bench::BenchReport report = bench::runBenchmark(scene, o);
    report.context = context->description();
    std::printf("%s", report.table().c_str());
    if (!args.json.empty())
        io::writeAtomically(args.json, io::Overwrite::Yes, [&](const std::filesystem::path& tmp) {
            std::ofstream(tmp) << report.toJson().dump(2) << "\n";
        });
    return 0;
}

}  // namespace phasecast::app
