// phasecast render FILE|SCENE --out DIR [--size WxH] [--phases all|ed,es|3|0-9]: one PNG per
// phase, DIR/phase_NNN.png numbered by the reference modality's frame, of the scene's layout
// (or --layout L, composed into one picture); with --views 3d,plane:0,axial one PNG per view
// per phase, DIR/<view>/phase_NNN.png (plane:N is written plane-N); with --movie FILE
// [--cycles N] [--fps F], a movie of whole heart cycles of the layout instead. The rendering
// itself is renderScene() (RenderJob.h), which `phasecast batch` runs for every item.
// Annotations are burnt in unless --no-annotations.
#include "Commands.h"

#include "ConsoleProgress.h"
#include "Options.h"
#include "RenderJob.h"
#include "SceneLoading.h"

#include "io/InputError.h"
#include "fusion/ViewSpec.h"
#include "render/GlContext.h"

#include <chrono>
#include <cstdio>
#include <optional>

namespace phasecast::app {

namespace {
std::vector<fusion::ViewSpec> parseViews(const std::string& list) {
    try {
        return fusion::parseViewList(list);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("render: --views: ") + e.what());
    }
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
    fusion::Scene scene = args.input.empty() ? demoScene({}, std::ref(progress)) : loadScene(args.input, std::ref(progress));
    progress.finish();
    const double loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!scene.referenceSequence()) throw io::InputError(args.input, "modalities", "expected a volume or plane modality to render");
    applyStandardView(scene, request.view);

    auto context = render::HeadlessContext::create();
    const RenderResult r = renderScene(scene, request, args.outDir, progress);
    if (args.quiet) return 0;
    if (request.pictures) {
        std::printf("read in %.2f s, uploaded %zu frames (%.1f MiB) in %.2f s\n", loadSeconds, r.uploadedFrames, r.gpuMiB,
                    r.uploadSeconds);
        std::printf("wrote %zu PNG file(s) of %dx%d to %s (%s, %.1f MiB of textures)\n", r.written.size(), request.size.x,
                    request.size.y, args.outDir.string().c_str(), render::glRendererString().c_str(), r.gpuMiB);
    } else {
        std::printf("wrote %zu frame(s) of %dx%d at %g fps to %s%s\n", r.movieFrames, request.size.x, request.size.y,
                    args.fps, r.written.back().string().c_str(),
                    r.moviePngSequence ? " (PNG frames: no movie codec opened)" : "");
    }
    return 0;
}

}  // namespace phasecast::app
