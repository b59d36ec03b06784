// phasecast-gpu: the benchmark on the built-in phantom, in a binary that needs only libepoxy
// and the GL loaders, for GPU machines that have none of phasecast's other libraries.
//   phasecast-gpu bench [--size WxH] [--volume N] [--phases P] [--frames F] [--json FILE [--overwrite]]
// Exit codes as phasecast's: 2 usage, 4 GPU/context, 5 the JSON could not be written.
#include "bench/BenchScenes.h"
#include "bench/Benchmark.h"

#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"
#include "io/output/OutputFile.h"
#include "render/GlContext.h"
#include "render/ShaderPreprocessor.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>

using namespace phasecast;

namespace {
ivec2 parseSize(const std::string& s) {
    int w = 0, h = 0;
    if (std::sscanf(s.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384)
        throw CLI::ValidationError("--size", "expected WxH, e.g. 1920x1080");
    return {w, h};
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"phasecast-gpu: ray-caster benchmark on the procedural beating-heart phantom"};
    app.require_subcommand(1);
    auto* bench = app.add_subcommand("bench", "time static, beating and reupload playback");
    std::string size = "1920x1080", json;
    int volume = 256, phases = 20, frames = 200;
    double stepScale = 0.5;
    bench->add_option("--size", size, "picture size WxH");
    bench->add_option("--volume", volume, "phantom voxels per axis")->check(CLI::Range(16, 1024));
    bench->add_option("--phases", phases, "phantom phases")->check(CLI::Range(1, 256));
    bench->add_option("--frames", frames, "measured frames per mode")->check(CLI::Range(10, 100000));
    bench->add_option("--step", stepScale, "ray step as a fraction of the voxel spacing")->check(CLI::Range(0.05, 4.0));
    bench->add_option("--json", json, "write the figures as JSON");
    bool overwrite = false;
    bench->add_flag("--overwrite", overwrite, "replace an existing --json file");
    bool fused = false;
    int usVolume = 96;
    bench->add_flag("--fused", fused, "add two ultrasound planes and a 3D ultrasound sequence to the MR");
    bench->add_option("--us-volume", usVolume, "voxels per axis of the 3D ultrasound")->check(CLI::Range(8, 512));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        if (!json.empty()) io::checkOutputTarget(json, overwrite ? io::Overwrite::Yes : io::Overwrite::No);
        auto context = render::HeadlessContext::create();
        render::requireGl45();
        std::printf("GL_RENDERER %s\nGL_VERSION  %s\ncontext     %s\n", render::glRendererString().c_str(),
                    render::glVersionString().c_str(), context->description().c_str());
        const auto t0 = std::chrono::steady_clock::now();
        fusion::Scene scene = bench::phantomMrScene(volume, phases);
        if (fused) scene = bench::withPhantomUltrasound(std::move(scene), usVolume);
        const auto t1 = std::chrono::steady_clock::now();
        scene.render.stepScale = stepScale;
        bench::BenchOptions o;
        o.size = parseSize(size);
        o.frames = frames;
        bench::BenchReport report = bench::runBenchmark(scene, o);
        report.context = context->description();
        std::printf("phantom %d^3 x %d phases uint16%s built in %.2f s\n%s", volume, phases,
                    fused ? (" + 2 US planes + 3D US " + std::to_string(usVolume) + "^3").c_str() : "",
                    std::chrono::duration<double>(t1 - t0).count(), report.table().c_str());
        if (!json.empty()) io::writeOutputFile(json, overwrite ? io::Overwrite::Yes : io::Overwrite::No, report.toJson().dump(2) + "\n");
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
