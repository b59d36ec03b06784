// phasecast-gpu bench [FILE]: the march timed on the built-in phantom or a volume file (static,
// beating, reupload, streamed...), or instead a layout's cost or the march's work-group shapes.
#include "bench/BenchCli.h"
#include "bench/BenchScenes.h"
#include "bench/Benchmark.h"
#include "bench/GpuCommands.h"
#include "bench/LayoutBench.h"

#include "fusion/DefaultScene.h"
#include "io/InputError.h"
#include "io/VolumeFileReader.h"
#include "io/output/OutputFile.h"
#include "render/GlContext.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace phasecast::bench {

namespace {
// The scene `phasecast render FILE` draws for a volume file (apps/SceneLoading's loadScene), and
// a line saying what it holds.
fusion::Scene fileScene(const std::filesystem::path& file, std::string& description) {
    auto seq = std::make_shared<fusion::VolumeSequence>(io::readVolumeFile(file));
    if (seq->components != 1)
        throw io::InputError(file, "components", "a volume modality needs one scalar per voxel; colour volumes are not supported");
    const ivec3 d = seq->geometry.dims;
    description = file.filename().string() + ": " + std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z) +
                  " x " + std::to_string(seq->frameCount()) + " phases " + fusion::scalarTypeName(seq->scalarType);
    return fusion::sceneForVolume(seq, file.stem().string(), file.string());
}

struct GpuBenchArgs {
    PhantomBenchArgs common;
    std::string input, layoutName;
    bool ceiling = false, fused = false, shading = false, overwrite = false, withoutMr = false, singleStep = false,
         noSkip = false;
    int usVolume = 96;
    std::vector<std::string> tileNames;
    std::vector<ivec2> tiles;  // from tileNames, checked
    BenchOptions options;
};

CLI::App* addBenchOptions(CLI::App& app, GpuBenchArgs& a) {
    auto* bench = app.add_subcommand("bench", "time static, beating and reupload playback");
    addPhantomBenchOptions(*bench, a.common);
    auto* inputOption = bench->add_option("file", a.input, "a NIfTI, MetaImage or NRRD cine to bench instead of the phantom");
    inputOption->excludes(bench->get_option("--volume"))->excludes(bench->get_option("--phases"));
    bench->add_option("--modes", a.common.modes, "modes to time, comma-separated")->delimiter(',')->check(CLI::IsMember(benchModes()));
    bench->add_flag("--ceiling", a.ceiling, "first measure the trilinear R16 fetch rate of the card");
    bench->add_flag("--shading", a.shading, "also time static and beating with gradient shading on (shaded vs unshaded)");
    bench->add_flag("--overwrite", a.overwrite, "replace an existing --json file");
    bench->add_flag("--fused", a.fused, "add two ultrasound planes and a 3D ultrasound sequence to the MR");
    auto* usOption = bench->add_option("--us-volume", a.usVolume, "voxels per axis of the 3D ultrasound")->check(CLI::Range(8, 512));
    bench->add_flag("--without-mr", a.withoutMr,
                    "with --fused: the MR layer at opacity 0 (no brick of it occupied, so never fetched), the same step: "
                    "what the ultrasound alone costs in the fused march")
        ->needs("--fused");
    // The simulated ultrasound is placed on the phantom's heart: a file's heart is elsewhere.
    inputOption->excludes("--fused")->excludes(usOption);
    bench->add_option("--tiles", a.tileNames, "instead: static with each of these march work-group shapes, e.g. 8x8,16x16,32x4")
        ->delimiter(',');
    bench->add_flag("--single-step", a.singleStep, "march one sample a loop iteration instead of two (the same picture)");
    bench->add_flag("--no-skip", a.noSkip, "march every sample: no empty-space skipping");
    bench->add_option("--layout", a.layoutName, "instead: the layout's cost (1, 1x2, 2x2, 1+3, plane, cardiac) against the 3D view alone");
    return bench;
}

// Inside the parse: the sizes and shapes the options name.
void checkBenchArgs(GpuBenchArgs& a) {
    a.options.size = parseSize(a.common.size);
    for (const std::string& name : a.tileNames) {
        const ivec2 tile = parseSize(name);
        if (tile.x * tile.y > 1024) throw CLI::ValidationError("--tiles", name + ": at most 1024 invocations a work group");
        a.tiles.push_back(tile);
    }
    a.options.frames = a.common.frames;
    a.options.ceiling = a.ceiling;
    a.options.pairedSteps = !a.singleStep;
    if (!a.common.modes.empty()) a.options.modes = a.common.modes;
}

void writeJson(const GpuBenchArgs& a, const std::string& text) {
    if (!a.common.json.empty()) io::writeOutputFile(a.common.json, a.overwrite ? io::Overwrite::Yes : io::Overwrite::No, text + "\n");
}

// The scene timed, and a line saying what it holds.
fusion::Scene benchScene(const GpuBenchArgs& a, std::string& description) {
    fusion::Scene scene = a.input.empty() ? phantomMrScene(a.common.volume, a.common.phases) : fileScene(a.input, description);
    if (a.fused) scene = withPhantomUltrasound(std::move(scene), a.usVolume);
    // Opacity 0, not hidden: a hidden layer would no longer set the step (Scene::stepMm).
    if (a.withoutMr) scene.volumes.front().opacity = 0.0;
    if (a.input.empty())
        description = "phantom " + std::to_string(a.common.volume) + "^3 x " + std::to_string(a.common.phases) + " phases uint16" +
                      (a.fused ? " + 2 US planes + 3D US " + std::to_string(a.usVolume) + "^3" : "") +
                      (a.withoutMr ? " (MR at opacity 0)" : "");
    return scene;
}

int runLayout(const GpuBenchArgs& a, const fusion::Scene& scene) {
    const auto layout = fusion::parseLayout(a.layoutName);
    if (!layout) throw std::invalid_argument("--layout expects 1, 1x2, 2x2, 1+3, plane or cardiac");
    const LayoutCost cost = runLayoutBenchmark(scene, *layout, a.options.size, a.common.frames);
    std::printf("%s", cost.table().c_str());
    writeJson(a, cost.toJson().dump(2));
    return 0;
}

int runTiles(const GpuBenchArgs& a, const fusion::Scene& scene, const std::string& description) {
    nlohmann::json timed = nlohmann::json::array();
    std::printf("%s: static, march work-group shape against GPU ms (median of %d frames)\n", description.c_str(), a.options.frames);
    for (const ivec2 tile : a.tiles) {
        BenchOptions t = a.options;
        t.tile = tile;
        t.modes = {"static"};
        const ModeResult m = runBenchmark(scene, t).modes.at(0);
        std::printf("  %3dx%-3d %8.3f ms GPU  %8.3f ms wall\n", tile.x, tile.y, m.medianGpuMs, m.medianWallMs);
        timed.push_back({{"tile", {tile.x, tile.y}}, {"medianGpuMs", m.medianGpuMs}, {"medianWallMs", m.medianWallMs}});
    }
    writeJson(a, nlohmann::json{{"input", description}, {"renderer", render::glRendererString()}, {"tiles", timed}}.dump(2));
    return 0;
}

int runBench(const GpuBenchArgs& a) {
    if (!a.common.json.empty()) io::checkOutputTarget(a.common.json, a.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
    const auto t0 = std::chrono::steady_clock::now();
    std::string description;
    fusion::Scene scene = benchScene(a, description);
    const auto t1 = std::chrono::steady_clock::now();
    // The input is read before the GL context is made: a bad file is exit 3 on any machine.
    auto context = render::HeadlessContext::create();
    render::requireGl45();
    std::printf("GL_RENDERER %s\nGL_VERSION  %s\ncontext     %s\n", render::glRendererString().c_str(),
                render::glVersionString().c_str(), context->description().c_str());
    applyViewArgs(a.common, scene);
    scene.render.skipEmptySpace = !a.noSkip;
    if (!a.layoutName.empty()) return runLayout(a, scene);
    if (!a.tiles.empty()) return runTiles(a, scene, description);
    BenchOptions o = a.options;
    if (a.shading) o.addShadedModes();
    BenchReport report = runBenchmark(scene, o);
    report.context = context->description();
    report.input = description;
    std::printf("%s, %s in %.2f s\n%s", description.c_str(), a.input.empty() ? "built" : "read",
                std::chrono::duration<double>(t1 - t0).count(), report.table().c_str());
    writeJson(a, report.toJson().dump(2));
    return 0;
}
}  // namespace

GpuCommand addBenchCommand(CLI::App& app) {
    auto args = std::make_shared<GpuBenchArgs>();
    GpuCommand c;
    c.app = addBenchOptions(app, *args);
    c.check = [args] { checkBenchArgs(*args); };
    c.run = [args] { return runBench(*args); };
    return c;
}

}  // namespace phasecast::bench
