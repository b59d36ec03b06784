// phasecast render FILE|SCENE --out DIR [--size WxH] [--phases all|3|0-9]: one PNG per phase,
// DIR/phase_NNN.png numbered by the reference modality's frame, of the scene's layout (or
// --layout L, composed into one picture); with --views 3d,plane:0,axial one PNG per view per
// phase, DIR/<view>/phase_NNN.png (plane:N is written plane-N); with --movie FILE [--cycles N]
// [--fps F], a movie of whole heart cycles of the layout instead (MovieExport).
#include "Commands.h"

#include "ConsoleProgress.h"
#include "MovieExport.h"
#include "Options.h"
#include "SceneLoading.h"

#include "fusion/SceneFrame.h"
#include "io/InputError.h"
#include "io/PngWriter.h"
#include "render/GlContext.h"
#include "render/GpuScene.h"
#include "render/LayoutRenderer.h"

#include <chrono>
#include <cstdio>
#include <optional>

namespace phasecast::app {

namespace fs = std::filesystem;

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
    render::GpuScene gpu;
    gpu.sync(scene, [&](std::size_t done, std::size_t total) { progress(double(done) / total, "uploading to the GPU"); });
    progress.finish();
    render::LayoutRenderer renderer;
    while (movie.step(renderer, gpu)) progress(movie.progress(), "rendering the movie");
    progress.finish();
    const std::filesystem::path written = movie.finish();
    if (!args.quiet)
        std::printf("wrote %zu frame(s) of %dx%d at %g fps to %s%s\n", movie.frameCount(), size.x, size.y, args.fps,
                    written.string().c_str(), movie.isPngSequence() ? " (PNG frames: no movie codec opened)" : "");
    return 0;
}

// --layout and --views, checked before anything is read.
struct ViewRequest {
    std::optional<fusion::LayoutKind> layout;
    std::vector<fusion::ViewSpec> views;  // empty: one composed picture
};

ViewRequest parseViewRequest(const RenderArgs& args) {
    ViewRequest r;
    if (!args.layout.empty() && !args.views.empty()) throw UsageError("render: give --layout or --views, not both");
    if (!args.layout.empty()) {
        r.layout = fusion::parseLayout(args.layout);
        if (!r.layout) throw UsageError("render: --layout expects 1, 1x2, 2x2, 1+3 or plane, got '" + args.layout + "'");
    }
    if (!args.views.empty()) {
        if (!args.movie.empty()) throw UsageError("render: --views writes pictures; a movie takes --layout");
        try {
            r.views = fusion::parseViewList(args.views);
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("render: --views: ") + e.what());
        }
    }
    return r;
}

// The scene's own state of a view (zoom, pan, oblique orientation) when it has one.
fusion::ViewState stateOf(const fusion::Scene& scene, const fusion::ViewSpec& spec) {
    for (const fusion::ViewState& v : scene.workspace.views)
        if (v.spec == spec) return v;
    fusion::ViewState v;
    v.spec = spec;
    return v;
}

void checkPlaneViews(const fusion::Scene& scene, const std::vector<fusion::ViewState>& views) {
    for (const auto& v : views)
        if (v.spec.kind == fusion::ViewKind::Plane &&
            (v.spec.plane >= int(scene.planes.size()) || !scene.planes[std::size_t(v.spec.plane)].visible))
            throw UsageError("render: view " + v.spec.name() + ": the scene has " + std::to_string(scene.planes.size()) +
                             " ultrasound plane(s)" + (v.spec.plane < int(scene.planes.size()) ? " and this one is hidden" : ""));
}
}  // namespace

int runRender(const RenderArgs& args) {
    const ivec2 size = parseSize(args.size);
    if (args.outDir.empty() && args.movie.empty()) throw UsageError("render: --out DIR is needed (or --movie FILE)");
    const ViewRequest request = parseViewRequest(args);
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
    if (request.layout) {
        // A layout named on the command line shows its own views.
        scene.workspace.layout = *request.layout;
        scene.workspace.views.clear();
    }
    std::vector<fusion::ViewState> views;
    for (const fusion::ViewSpec& spec : request.views) views.push_back(stateOf(scene, spec));
    checkPlaneViews(scene, views.empty() ? fusion::slotViews(scene.workspace, scene.planes.size()) : views);
    if (!args.movie.empty()) return renderMovie(scene, args, size, progress);
    const std::size_t frames = scene.referenceFrameCount();
    const std::vector<std::size_t> phases = parsePhases(args.phases, frames);

    // One folder per view with --views, else the pictures go into --out itself.
    std::vector<fs::path> folders;
    if (views.empty()) folders.push_back(args.outDir);
    for (const auto& v : views) folders.push_back(args.outDir / v.spec.fileName());
    std::vector<std::vector<fs::path>> targets(folders.size());
    for (std::size_t f = 0; f < folders.size(); ++f) {
        std::error_code ec;
        fs::create_directories(folders[f], ec);
        if (!fs::is_directory(folders[f])) throw io::InputError(folders[f], "--out", "cannot create the output folder");
        for (std::size_t k : phases) {
            char name[32];
            std::snprintf(name, sizeof name, "phase_%03zu.png", k);
            targets[f].push_back(folders[f] / name);
            if (!args.overwrite && fs::exists(targets[f].back()))
                throw io::InputError(targets[f].back(), "", "exists already; not overwriting it (pass --overwrite)");
        }
    }

    auto context = render::HeadlessContext::create();
    render::requireGl45();
    const auto uploadStarted = std::chrono::steady_clock::now();
    render::GpuScene gpu;
    gpu.sync(scene, [&](std::size_t done, std::size_t total) { progress(double(done) / total, "uploading to the GPU"); });
    glFinish();
    progress.finish();
    const double uploadSeconds = secondsSince(uploadStarted);
    if (!args.quiet)
        std::printf("read in %.2f s, uploaded %zu frames (%.1f MiB) in %.2f s\n", loadSeconds, gpu.uploadCount(),
                    gpu.gpuBytes() / 1048576.0, uploadSeconds);
    render::LayoutRenderer renderer;
    const auto& reference = scene.volumes.empty() ? scene.planes.at(0).images : scene.volumes[0].sequence;
    const io::Overwrite overwrite = args.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    for (std::size_t i = 0; i < phases.size(); ++i) {
        const fusion::SceneFrame frame = fusion::frameAt(scene, reference->framePhases[phases[i]]);
        if (views.empty()) io::writePng(renderer.render(scene, frame, gpu, size), targets[0][i], overwrite);
        for (std::size_t v = 0; v < views.size(); ++v)
            io::writePng(renderer.renderSingle(scene, frame, gpu, views[v], size), targets[v][i], overwrite);
        progress(double(i + 1) / phases.size(), "rendering phases");
    }
    progress.finish();
    if (!args.quiet)
        std::printf("wrote %zu PNG file(s) of %dx%d to %s (%s, %.1f MiB of textures)\n", phases.size() * folders.size(),
                    size.x, size.y, args.outDir.string().c_str(), render::glRendererString().c_str(),
                    gpu.gpuBytes() / 1048576.0);
    return 0;
}

}  // namespace phasecast::app
