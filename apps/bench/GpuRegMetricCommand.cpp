// phasecast-gpu regmetric MR US: the registration metric (MIND-SSC) in compute passes on a real
// MR-US pair, the 3D pair registered from its pose and planes from a warm start, timed
// (apps/bench/RegistrationBench.h).
#include "bench/GpuCommands.h"
#include "bench/RegistrationBench.h"

#include "io/output/OutputFile.h"
#include "render/GlContext.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

namespace phasecast::bench {

namespace {
struct RegMetricArgs {
    std::string mr, us, json;
    RegistrationBenchOptions options;
    bool overwrite = false;
};

int runRegMetric(const RegMetricArgs& a) {
    const io::Overwrite ow = a.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    if (!a.json.empty()) io::checkOutputTarget(a.json, ow);
    auto context = render::HeadlessContext::create();
    render::requireGl45();
    std::printf("GL_RENDERER %s\ncontext     %s\n", render::glRendererString().c_str(), context->description().c_str());
    const nlohmann::ordered_json figures = runRegistrationBench(a.mr, a.us, a.options);
    if (!a.json.empty()) io::writeOutputFile(a.json, ow, figures.dump(2) + "\n");
    return 0;
}
}  // namespace

GpuCommand addRegMetricCommand(CLI::App& app) {
    auto args = std::make_shared<RegMetricArgs>();
    RegMetricArgs& a = *args;
    auto* cmd = app.add_subcommand("regmetric", "time the registration metric (MIND-SSC) on the GPU on a real MR-US pair");
    cmd->add_option("mr", a.mr, "the MR (NIfTI, MetaImage or NRRD), e.g. Case24-T1.nii.gz")->required();
    cmd->add_option("us", a.us, "the 3D ultrasound on the MR's world, e.g. Case24-US.nii.gz")->required();
    cmd->add_option("--evaluations", a.options.evaluations, "timed metric evaluations per level")->check(CLI::Range(1, 10000));
    cmd->add_option("--planes", a.options.planes, "resliced planes registered from a warm start")->check(CLI::Range(0, 1000));
    cmd->add_flag("!--no-volume", a.options.volume, "leave out the 3D registration (minutes on a software renderer)");
    cmd->add_option("--json", a.json, "write the figures as JSON");
    cmd->add_flag("--overwrite", a.overwrite, "replace an existing --json file");
    GpuCommand c;
    c.app = cmd;
    c.run = [args] { return runRegMetric(*args); };
    return c;
}

}  // namespace phasecast::bench
