// phasecast view FILE|SCENE [--capture FILE --after-frames N] [--script "..."], and `phasecast`
// alone: the viewer on the demo, or, with no display, the demo rendered headless to PNG files.
#include "Commands.h"

#include "Options.h"
#include "SceneLoading.h"
#include "io/InputError.h"
#include "io/output/OutputFile.h"
#include "viewer/SceneLoader.h"
#include "viewer/Viewer.h"

#include <cstdio>
#include <optional>
#include <ctime>

namespace phasecast::app {

int runView(const ViewArgs& args) {
    ViewerOptions o;
    o.size = parseSize(args.size);
    o.capture = args.capture;
    o.overwriteCapture = args.overwrite;
    // Refused at once (exit 5), before the window opens and the scene loads.
    if (!args.capture.empty()) io::checkOutputTarget(args.capture, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
    o.afterFrames = std::max(1, args.afterFrames);
    o.record = args.record;
    o.overwriteRecord = args.overwrite;
    if (!args.record.empty()) io::checkOutputTarget(args.record, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
    o.script = args.script;
    o.gpuBudgetBytes = std::size_t(args.gpuBudgetMiB * 1048576.0);
    o.annotations = args.annotations;
    o.title = args.input.empty() ? "phasecast - demo" : "phasecast - " + args.input;
    const std::filesystem::path file = args.input;
    // A missing file is refused at once (exit 3); one that fails to parse is shown in the window.
    std::error_code ec;
    if (!file.empty() && !std::filesystem::exists(file, ec))
        throw io::InputError(file, "", ec ? "cannot be reached: " + ec.message() : std::string("no such file"));
    std::optional<fusion::LayoutKind> layout;
    if (!args.layout.empty()) {
        layout = fusion::parseLayout(args.layout);
        if (!layout) throw UsageError("view: --layout expects 1, 1x2, 2x2, 1+3 or plane, got '" + args.layout + "'");
    }
    const auto withLayout = [layout](fusion::Scene scene) {
        if (layout) scene.workspace.layout = *layout;
        return scene;
    };
    if (!file.empty()) return Viewer(file, withLayout, o).run();
    Viewer viewer(SceneSource([withLayout](const io::Progress& p) { return withLayout(demoScene({}, p)); }), file, o);
    return viewer.run();
}

int runDefault() {
    if (displayAvailable()) return runView({});
    const std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    RenderArgs r;
    r.outDir = std::filesystem::absolute(std::string("phasecast-demo-") + stamp);
    std::printf("no display: rendering the built-in demo headless, one PNG per phase\n");
    return runRender(r);
}

}  // namespace phasecast::app
