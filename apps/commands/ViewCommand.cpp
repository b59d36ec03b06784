// phasecast view FILE|SCENE [--capture FILE --after-frames N] [--script "..."], and `phasecast`
// alone: the viewer on the demo, or, with no display, the demo rendered headless to PNG files.
#include "Commands.h"
#include "commands/CommandLine.h"

#include "Options.h"
#include "SceneLoading.h"
#include "fusion/DefaultScene.h"
#include "io/InputError.h"
#include "io/output/OutputFile.h"
#include "viewer/SceneLoader.h"
#include "viewer/Viewer.h"

#include <cstdio>
#include <optional>
#include <ctime>

#include <CLI/CLI.hpp>

#include <memory>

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
        if (!layout) throw UsageError("view: --layout expects 1, 1x2, 2x2, 1+3, plane or cardiac, got '" + args.layout + "'");
    }
    // A thick-slice stack opened alone (a cine short-axis stack) opens in the cardiac workspace:
    // its coronal and sagittal reformats would be smears of a few slices (issue 22).
    const bool sceneFile = file.extension() == ".json";
    const auto withLayout = [layout, sceneFile](fusion::Scene scene) {
        if (layout) fusion::applyLayout(scene, *layout);
        else if (!sceneFile && scene.workspace.layout == fusion::LayoutKind::Single && scene.workspace.views.empty() &&
                 fusion::hasThickSliceReference(scene))
            fusion::applyLayout(scene, fusion::LayoutKind::Cardiac);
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

Command addViewCommand(CLI::App& cli, SharedOptions& shared) {
    auto args = std::make_shared<ViewArgs>();
    ViewArgs& a = *args;
    auto* cmd = cli.add_subcommand("view", "open the viewer");
    cmd->add_option("input", a.input, "volume file or scene (.json); the demo when omitted");
    cmd->add_option("--capture", a.capture, "write the view to this PNG after --after-frames frames and quit");
    cmd->add_flag("--overwrite", a.overwrite, "replace an existing --capture or --record file");
    cmd->add_option("--record", a.record, "record what the live (igtl://) modalities receive as a PLUS sequence FILE.igs.mha");
    addMemoryBudgetOption(*cmd, shared);
    cmd->add_option("--after-frames", a.afterFrames, "frames to render before the capture")->check(CLI::Range(1, 100000));
    cmd->add_option("--size", a.size, "window size WxH")->capture_default_str();
    cmd->add_option("--gpu-budget", a.gpuBudgetMiB, "GPU memory for frames in MiB; sequences over it stream")
        ->check(CLI::Range(1.0, 1e7));
    cmd->add_flag("!--no-annotations", a.annotations, "start with annotations off (key A toggles them)");
    cmd->add_option("--layout", a.layout, "views: 1, 1x2, 2x2, 1+3, plane, cardiac (the scene's when omitted)");
    cmd->add_option("--script", a.script, "actions to run, e.g. \"pause; phase 0.25; opacity 1 0.5; save s.json\" (docs/USER_GUIDE.md)");
    return {cmd, [args] { return runView(*args); }};
}

}  // namespace phasecast::app
