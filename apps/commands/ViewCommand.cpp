// phasecast view FILE|SCENE [--capture FILE --after-frames N], and `phasecast` alone: the
// viewer on the demo, or, with no display, the demo rendered headless to PNG files.
#include "Commands.h"

#include "ConsoleProgress.h"
#include "Options.h"
#include "SceneLoading.h"
#include "viewer/Viewer.h"

#include <cstdio>
#include <ctime>

namespace phasecast::app {

int runView(const ViewArgs& args) {
    ConsoleProgress progress;
    fusion::Scene scene = args.input.empty() ? demoScene({}, std::ref(progress)) : loadScene(args.input, std::ref(progress));
    progress.finish();
    ViewerOptions o;
    o.size = parseSize(args.size);
    o.capture = args.capture;
    o.afterFrames = std::max(1, args.afterFrames);
    o.title = args.input.empty() ? "phasecast - demo" : "phasecast - " + args.input;
    Viewer viewer(std::move(scene), o);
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
