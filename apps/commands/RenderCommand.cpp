// phasecast render FILE|SCENE --out DIR [--size WxH] [--phases all|ed,es|3|0-9]: one PNG per
// phase, DIR/phase_NNN.png numbered by the reference modality's frame, of the scene's layout
// (or --layout L, composed into one picture); with --views 3d,plane:0,axial one PNG per view
// per phase, DIR/<view>/phase_NNN.png (plane:N is written plane-N); with --movie FILE
// [--cycles N] [--fps F], a movie of whole heart cycles of the layout instead. The rendering
// itself is renderScene() (RenderJob.h), which `phasecast batch` runs for every item.
// Annotations are burnt in unless --no-annotations.
#include "Commands.h"
#include "commands/CommandLine.h"

#include "ConsoleProgress.h"
#include "Log.h"
#include "Options.h"
#include "ProgressiveLoad.h"
#include "RenderJob.h"
#include "SceneLoading.h"

#include "io/InputError.h"
#include "io/scene/MeasurementMarkups.h"
#include "fusion/ViewSpec.h"
#include "render/GlContext.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>

namespace phasecast::app {

namespace {
std::vector<fusion::ViewSpec> parseViews(const std::string& list) {
    try {
        return fusion::parseViewList(list);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("render: --views: ") + e.what());
    }
}

// The folders a failed render made and left empty (DIR and its view folders): removed, so that
// a failure leaves nothing behind (issue 22). A folder with anything in it stays.
void removeEmptyFolders(const std::filesystem::path& folder) {
    std::error_code ec;
    if (!std::filesystem::is_directory(std::filesystem::symlink_status(folder, ec))) return;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
        if (entry.is_directory(ec) && !entry.is_symlink(ec)) removeEmptyFolders(entry.path());
    if (std::filesystem::is_empty(folder, ec)) std::filesystem::remove(folder, ec);
}
}  // namespace

int runRender(const RenderArgs& args) {
    RenderRequest request;
    request.size = parseSize(args.size);
    request.phases = args.phases;
    request.view = args.view;
    request.overwrite = args.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    request.pictures = args.movie.empty();
    request.movie = args.movie;
    request.cycles = args.cycles;
    request.fps = args.fps;
    request.gpuBudgetBytes = std::size_t(args.gpuBudgetMiB * 1048576.0);
    request.annotations = args.annotations;
    request.layout = args.layout;
    if (!args.views.empty()) {
        for (const fusion::ViewSpec& v : parseViews(args.views)) request.views.push_back(v.name());
    }
    if (args.outDir.empty() && args.movie.empty()) throw UsageError("render: --out DIR is needed (or --movie FILE)");
    checkDrawable(request);

    ConsoleProgress progress(!args.quiet);
    const auto started = std::chrono::steady_clock::now();
    const auto since = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
    // A lone NIfTI file is read frame by frame on a worker while the GL context starts and
    // phase 0 is drawn (ProgressiveLoad); the progress is reported from this thread.
    std::unique_ptr<ProgressiveLoad> arriving;
    if (!args.input.empty() && opensProgressively(args.input)) arriving = std::make_unique<ProgressiveLoad>(args.input);
    std::unique_ptr<render::HeadlessContext> early;
    fusion::Scene scene;
    if (arriving) {
        early = render::HeadlessContext::create();
        scene = arriving->firstScene();
    } else {
        scene = args.input.empty() ? demoScene({}, std::ref(progress)) : loadScene(args.input, std::ref(progress));
    }
    progress.finish();
    io::addMeasurementMarkups(scene, args.markups);  // drawn with their values in every view they show in
    warnPlanesWithoutScale(scene);
    const double loadSeconds = since();
    log::debug("render: {}: {} volume layer(s), {} plane layer(s), read in {:.2f} s", args.input.empty() ? "the demo" : args.input,
               scene.volumes.size(), scene.planes.size(), loadSeconds);
    if (!scene.referenceSequence()) throw io::InputError(args.input, "modalities", "expected a volume or plane modality to render");
    applyStandardView(scene, request.view);

    if (!early) early = render::HeadlessContext::create();
    log::debug("render: GL_RENDERER {}", render::glRendererString());
    std::error_code ec;
    const bool outDirExisted = args.outDir.empty() || std::filesystem::exists(args.outDir, ec);
    RenderResult r;
    try {
        r = renderScene(scene, request, args.outDir, progress, arriving.get());
    } catch (...) {
        if (!outDirExisted) removeEmptyFolders(args.outDir);
        throw;
    }
    if (args.quiet) return 0;
    if (arriving && request.pictures) {
        std::printf("progressive read: frame 0 read after %.2f s and on the GPU after %.2f s, first picture written after %.2f s"
                    " (its render %.2f s), all %zu frames resident after %.2f s (%zu host copies dropped after upload)\n",
                    loadSeconds, loadSeconds + r.firstFrameResidentSeconds, loadSeconds + r.firstPictureSeconds,
                    r.firstPictureSeconds - r.firstFrameResidentSeconds, arriving->total(),
                    loadSeconds + std::max(r.allResidentSeconds, r.uploadSeconds), arriving->hostFramesReleased());
    }
    if (request.pictures) {
        std::printf("read in %.2f s, uploaded %zu frames (%.1f MiB) in %.2f s\n", loadSeconds, r.uploadedFrames, r.gpuMiB,
                    r.uploadSeconds);
        std::printf("wrote %zu PNG file(s) of %dx%d to %s (%s, %.1f MiB of textures)\n", r.written.size(), request.size.x,
                    request.size.y, args.outDir.string().c_str(), render::glRendererString().c_str(), r.gpuMiB);
    } else {
        std::printf("wrote %zu frame(s) of %dx%d at %g fps%s to %s%s\n", r.movieFrames, request.size.x, request.size.y,
                    r.movieFps, args.fps > 0 ? "" : " (one frame per acquired phase)", r.written.back().string().c_str(),
                    r.moviePngSequence ? " (PNG frames: no movie codec opened)" : "");
    }
    return 0;
}

Command addRenderCommand(CLI::App& cli, SharedOptions& shared) {
    auto args = std::make_shared<RenderArgs>();
    RenderArgs& a = *args;
    auto* cmd = cli.add_subcommand("render", "render phases to PNG files (headless)");
    cmd->add_option("input", a.input, "volume file or scene (.json); the demo when omitted");
    cmd->add_option("--out", a.outDir, "output folder (needed unless --movie)");
    cmd->add_option("--size", a.size, "picture size WxH")->capture_default_str();
    cmd->add_option("--phases", a.phases, "frames of the reference modality: all, ed,es, 3, 0-9, 0,5,10-12")->capture_default_str();
    cmd->add_option("--view", a.view, "standard view: anterior, posterior, left, right, superior, inferior")
        ->check(CLI::IsMember({"anterior", "posterior", "left", "right", "superior", "inferior"}));
    cmd->add_option("--layout", a.layout, "views composed into one picture: 1, 1x2, 2x2, 1+3, plane, cardiac");
    auto* views = cmd->add_option("--views", a.views, "one picture per view: 3d,plane:N,axial,coronal,sagittal,oblique,acquired (files DIR/<view>/phase_NNN.png; plane:N as plane-N)");
    cmd->add_flag("--overwrite", a.overwrite, "replace existing pictures");
    cmd->add_option("--movie", a.movie, "write a movie (.mp4 or .avi) of whole heart cycles instead of PNGs");
    cmd->add_option("--cycles", a.cycles, "heart cycles in the movie")->check(CLI::Range(0.01, 1000.0))->capture_default_str();
    cmd->add_option("--fps", a.fps, "movie frame rate, frames timed by the heart rate (default: one frame per acquired phase, at the heart rate)")
        ->check(CLI::Range(1.0, 240.0));
    cmd->add_flag("--quiet", a.quiet, "no progress output");
    cmd->add_option("--markups", a.markups, "3D Slicer markups (.mrk.json): its lines and angles drawn with their values (repeatable)");
    cmd->add_option("--gpu-budget", a.gpuBudgetMiB, "GPU memory for frames in MiB; sequences over it stream (default: what the driver reports free)")
        ->check(CLI::Range(1.0, 1e7));
    cmd->add_flag("!--no-annotations", a.annotations, "no orientation marker, phase/time, ED/ES tag or legend in the pictures");
    addMemoryBudgetOption(*cmd, shared);
    return {cmd, [args, views] {
                // CLI11 takes an empty list ("--views ''") as given; a render needs at least one view.
                if (views->count() > 0 && args->views.empty()) throw UsageError("render: --views: no view given");
                return runRender(*args);
            }};
}

}  // namespace phasecast::app
