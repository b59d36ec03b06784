// phasecast-gpu: the benchmark on the built-in phantom, in a binary that needs only libepoxy
// and the GL loaders, for GPU machines that have none of phasecast's other libraries.
//   phasecast-gpu bench [--size WxH] [--volume N] [--phases P] [--frames F] [--step S]
//                       [--modes static,beating,reupload,streamed] [--ceiling] [--fused] [--shading]
//                       [--no-skip] [--layout L] [--json FILE [--overwrite]]
// Exit codes as phasecast's: 2 usage, 4 GPU/context, 5 the JSON could not be written.
// The VTK figures come from the separate phasecast-vtk-peer (apps/bench/vtkpeer).
#include "bench/BenchCli.h"
#include "bench/BenchScenes.h"
#include "bench/Benchmark.h"
#include "bench/LayoutBench.h"

#include "io/output/OutputFile.h"
#include "render/GlContext.h"
#include "render/ShaderPreprocessor.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>

using namespace phasecast;

int main(int argc, char** argv) {
    CLI::App app{"phasecast-gpu: ray-caster benchmark on the procedural beating-heart phantom"};
    app.require_subcommand(1);
    auto* bench = app.add_subcommand("bench", "time static, beating and reupload playback");
    bench::PhantomBenchArgs args;
    bench::addPhantomBenchOptions(*bench, args);
    bench->add_option("--modes", args.modes, "modes to time, comma-separated")
        ->delimiter(',')
        ->check(CLI::IsMember(bench::benchModes()));
    bool ceiling = false, fused = false;
    bench->add_flag("--ceiling", ceiling, "first measure the trilinear R16 fetch rate of the card");
    bool shading = false;
    bench->add_flag("--shading", shading, "also time static and beating with gradient shading on (shaded vs unshaded)");
    bool overwrite = false;
    bench->add_flag("--overwrite", overwrite, "replace an existing --json file");
    int usVolume = 96;
    bench->add_flag("--fused", fused, "add two ultrasound planes and a 3D ultrasound sequence to the MR");
    bench->add_option("--us-volume", usVolume, "voxels per axis of the 3D ultrasound")->check(CLI::Range(8, 512));
    bool noSkip = false;
    bench->add_flag("--no-skip", noSkip, "march every sample: no empty-space skipping");
    bench::BenchOptions o;
    std::string layoutName;
    bench->add_option("--layout", layoutName, "instead: the layout's cost (1, 1x2, 2x2, 1+3, plane) against the 3D view alone");
    try {
        app.parse(argc, argv);
        o.size = bench::parseSize(args.size);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    o.frames = args.frames;
    o.ceiling = ceiling;
    if (!args.modes.empty()) o.modes = args.modes;
    try {
        if (!args.json.empty()) io::checkOutputTarget(args.json, overwrite ? io::Overwrite::Yes : io::Overwrite::No);
        auto context = render::HeadlessContext::create();
        render::requireGl45();
        std::printf("GL_RENDERER %s\nGL_VERSION  %s\ncontext     %s\n", render::glRendererString().c_str(),
                    render::glVersionString().c_str(), context->description().c_str());
        const auto t0 = std::chrono::steady_clock::now();
        fusion::Scene scene = bench::phantomMrScene(args.volume, args.phases);
        if (fused) scene = bench::withPhantomUltrasound(std::move(scene), usVolume);
        const auto t1 = std::chrono::steady_clock::now();
        scene.render.stepScale = args.stepScale;
        scene.render.skipEmptySpace = !noSkip;
        if (!layoutName.empty()) {
            const auto layout = fusion::parseLayout(layoutName);
            if (!layout) throw std::invalid_argument("--layout expects 1, 1x2, 2x2, 1+3 or plane");
            const bench::LayoutCost cost = bench::runLayoutBenchmark(scene, *layout, o.size, args.frames);
            std::printf("%s", cost.table().c_str());
            if (!args.json.empty())
                io::writeOutputFile(args.json, overwrite ? io::Overwrite::Yes : io::Overwrite::No, cost.toJson().dump(2) + "\n");
            return 0;
        }
        if (shading) o.addShadedModes();
        bench::BenchReport report = bench::runBenchmark(scene, o);
        report.context = context->description();
        std::printf("phantom %d^3 x %d phases uint16%s built in %.2f s\n%s", args.volume, args.phases,
                    fused ? (" + 2 US planes + 3D US " + std::to_string(usVolume) + "^3").c_str() : "",
                    std::chrono::duration<double>(t1 - t0).count(), report.table().c_str());
        if (!args.json.empty())
            io::writeOutputFile(args.json, overwrite ? io::Overwrite::Yes : io::Overwrite::No, report.toJson().dump(2) + "\n");
        return 0;
    } catch (const io::OutputError& e) {
        std::fprintf(stderr, "phasecast-gpu: output not written: %s\n", e.what());
        return 5;
    } catch (const render::ContextError& e) {
        std::fprintf(stderr, "phasecast-gpu: %s\n", e.what());
        return 4;
    } catch (const render::ShaderError& e) {
        std::fprintf(stderr, "phasecast-gpu: %s\n", e.what());
        return 4;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "phasecast-gpu: %s\n", e.what());
        return 1;
    }
}
