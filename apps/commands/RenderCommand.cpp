// phasecast render FILE|SCENE --out DIR [--size WxH] [--phases all|3|0-9]: one PNG per phase,
// DIR/phase_NNN.png numbered by the reference modality's frame; with --movie FILE [--cycles N]
// [--fps F], a movie of whole heart cycles instead (MovieExport).
#include "Commands.h"

#include "ConsoleProgress.h"
#include "GpuFit.h"
#include "MovieExport.h"
#include "Options.h"
#include "SceneLoading.h"

#include "fusion/SceneFrame.h"
#include "io/InputError.h"
#include "io/PngWriter.h"
#include "render/GlContext.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

#include <chrono>
#include <cstdio>

namespace phasecast::app {

namespace {
int renderMovie(const fusion::Scene& scene, const RenderArgs& args, ivec2 size, ConsoleProgress& progress) {
    MovieRequest request;
    request.file = args.movie;
    request.cycles = args.cycles;
    request.fps = args.fps;
    request.size = size;
    request.overwrite = args.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    MovieExport movie(scene, request);  // refuses an existing file before the GPU work
    auto context = render::HeadlessContext::create();
    render::requireGl45();
    checkSceneFitsGpu(scene);  // exit 4 with the sizes, before a texture is made
    render::GpuScene gpu;
    gpu.sync(scene, [&](std::size_t done, std::size_t total) { progress(double(done) / total, "uploading to the GPU"); });
    checkUploadSucceeded(scene);
    progress.finish();
    render::RayCaster caster;
    while (movie.step(caster, gpu)) progress(movie.progress(), "rendering the movie");
    progress.finish();
    const std::filesystem::path written = movie.finish();
    if (!args.quiet)
        std::printf("wrote %zu frame(s) of %dx%d at %g fps to %s%s\n", movie.frameCount(), size.x, size.y, args.fps,
                    written.string().c_str(), movie.isPngSequence() ? " (PNG frames: no movie codec opened)" : "");
    return 0;
}
}  // namespace

int runRender(const RenderArgs& args) {
    namespace fs = std::filesystem;
    const ivec2 size = parseSize(args.size);
    if (args.outDir.empty() && args.movie.empty()) throw UsageError("render: --out DIR is needed (or --movie FILE)");
    ConsoleProgress progress(!args.quiet);
    const auto started = std::chrono::steady_clock::now();
    const auto secondsSince = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    fusion::Scene scene = args.input.empty() ? demoScene({}, std::ref(progress)) : loadScene(args.input, std::ref(progress));
    progress.finish();
    const double loadSeconds = secondsSince(started);
    if (!args.view.empty()) {
        const auto [lo, hi] = scene.worldBounds();
        for (int v = 0; v < 6; ++v)
            if (args.view == fusion::anatomicalViewName(fusion::AnatomicalView(v)))
                scene.camera = fusion::Camera::standardView(fusion::AnatomicalView(v), lo, hi, scene.camera.fovYDegrees);
    }
    if (!args.movie.empty()) return renderMovie(scene, args, size, progress);
    const std::size_t frames = scene.referenceFrameCount();
    const std::vector<std::size_t> phases = parsePhases(args.phases, frames);

    const io::Overwrite overwrite = args.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    io::makeOutputFolder(args.outDir);
    std::vector<fs::path> targets;
    for (std::size_t k : phases) {
        char name[32];
        std::snprintf(name, sizeof name, "phase_%03zu.png", k);
        targets.push_back(args.outDir / name);
        io::checkOutputTarget(targets.back(), overwrite);  // every picture refused before the first is rendered
    }

    auto context = render::HeadlessContext::create();
    render::requireGl45();
    const auto uploadStarted = std::chrono::steady_clock::now();
    checkSceneFitsGpu(scene);  // exit 4 with the sizes, before a texture is made
    render::GpuScene gpu;
    gpu.sync(scene, [&](std::size_t done, std::size_t total) { progress(double(done) / total, "uploading to the GPU"); });
    checkUploadSucceeded(scene);
    glFinish();
    progress.finish();
    const double uploadSeconds = secondsSince(uploadStarted);
    if (!args.quiet)
        std::printf("read in %.2f s, uploaded %zu frames (%.1f MiB) in %.2f s\n", loadSeconds, gpu.uploadCount(),
                    gpu.gpuBytes() / 1048576.0, uploadSeconds);
    render::RayCaster caster;
    const auto& reference = scene.volumes.empty() ? scene.planes.at(0).images : scene.volumes[0].sequence;
    for (std::size_t i = 0; i < phases.size(); ++i) {
        const double phi = reference->framePhases[phases[i]];
        const fusion::RgbaImage image = caster.render(scene, fusion::frameAt(scene, phi), gpu, size);
        io::writePng(image, targets[i], overwrite);
        progress(double(i + 1) / phases.size(), "rendering phases");
    }
    progress.finish();
    if (!args.quiet)
        std::printf("wrote %zu PNG file(s) of %dx%d to %s (%s, %.1f MiB of textures)\n", phases.size(), size.x, size.y,
                    args.outDir.string().c_str(), render::glRendererString().c_str(), gpu.gpuBytes() / 1048576.0);
    return 0;
}

}  // namespace phasecast::app
