// phasecast-gpu live: a live OpenIGTLink stream over 127.0.0.1 into the live texture ring,
// drawn offscreen and timed (apps/bench/LiveBench.h).
#include "bench/GpuCommands.h"
#include "bench/LiveBench.h"

#include "io/output/OutputFile.h"
#include "render/GlContext.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

namespace phasecast::bench {

namespace {
struct LiveArgs {
    double seconds = 10.0;
    std::string size, json;
    double rate = 0.0;
    bool overwrite = false;
};

CLI::App* addLiveOptions(CLI::App& app, LiveArgs& a) {
    auto* live = app.add_subcommand("live", "time a live OpenIGTLink stream over 127.0.0.1: receipt -> presented, skipped, dropped");
    live->add_option("--seconds", a.seconds, "seconds of sending per case")->check(CLI::Range(0.1, 600.0));
    auto* size = live->add_option("--size", a.size, "one case instead of the four: its frame size, WxH or WxHxD");
    live->add_option("--rate", a.rate, "the case's frames per second")->check(CLI::Range(0.5, 1000.0))->needs(size);
    size->needs("--rate");
    live->add_option("--json", a.json, "also write the report as JSON");
    live->add_flag("--overwrite", a.overwrite, "replace an existing --json file");
    return live;
}

// "WxH" or "WxHxD", each 1..4096 (D 1..1024, 256 MiB at most); throws CLI::ValidationError.
ivec3 parseLiveSize(const std::string& text) {
    ivec3 d{1, 1, 1};
    char tail = 0;
    const int n = std::sscanf(text.c_str(), "%dx%dx%d%c", &d.x, &d.y, &d.z, &tail);
    if (n == 3 || n == 2) {
        if (n == 2) d.z = 1;
        if (d.x >= 1 && d.y >= 1 && d.z >= 1 && d.x <= 4096 && d.y <= 4096 && d.z <= 1024 && double(d.x) * d.y * d.z <= 256.0 * 1048576.0)
            return d;
    }
    throw CLI::ValidationError("--size", "expected WxH or WxHxD of at most 4096x4096x1024 and 256 MiB, found '" + text + "'");
}

int runLive(const LiveArgs& a, const std::vector<LiveCase>& cases) {
    const io::Overwrite overwrite = a.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    if (!a.json.empty()) io::checkOutputTarget(a.json, overwrite);
    auto context = render::HeadlessContext::create();
    render::requireGl45();
    std::printf("GL_RENDERER %s\nlive: OpenIGTLink over 127.0.0.1, uint8 frames, %.1f s a case\n", render::glRendererString().c_str(), a.seconds);
    nlohmann::json report = {{"renderer", render::glRendererString()}, {"context", context->description()}, {"cases", nlohmann::json::array()}};
    for (const LiveCase& c : cases) {
        const LiveCaseResult r = runLiveCase(c);
        std::printf("%s\n", r.line().c_str());
        std::fflush(stdout);
        report["cases"].push_back(r.toJson());
    }
    if (!a.json.empty()) io::writeOutputFile(a.json, overwrite, report.dump(2) + "\n");
    return 0;
}
}  // namespace

GpuCommand addLiveCommand(CLI::App& app) {
    auto args = std::make_shared<LiveArgs>();
    auto cases = std::make_shared<std::vector<LiveCase>>();
    GpuCommand c;
    c.app = addLiveOptions(app, *args);
    c.check = [args, cases] {
        *cases = args->size.empty() ? liveCases(args->seconds)
                                    : std::vector<LiveCase>{{parseLiveSize(args->size), args->rate, args->seconds}};
    };
    c.run = [args, cases] { return runLive(*args, *cases); };
    return c;
}

}  // namespace phasecast::bench
