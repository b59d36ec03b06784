// phasecast-gpu: the benchmark on the built-in phantom or on a volume file, in a binary that
// needs only libepoxy, the GL loaders, zlib and libdeflate, for GPU machines that have none of
// phasecast's other libraries.
//   phasecast-gpu bench [FILE] [--size WxH] [--volume N] [--phases P] [--frames F] [--step S]
//                       [--modes static,beating,reupload,streamed,beating-paced,streamed-paced] [--ceiling] [--fused [--without-mr]] [--shading]
//                       [--no-skip] [--single-step] [--layout L] [--tiles 8x8,16x16,...] [--json FILE [--overwrite]]
//   phasecast-gpu regmetric MR US [--evaluations N] [--planes P] [--no-volume] [--json FILE [--overwrite]]
//     the registration metric on the GPU (apps/bench/RegistrationBench.h): a real MR-US pair
//     (RESECT case 24) registered in 3D and as 2D planes from a warm start, timed.
//   phasecast-gpu live [--seconds S] [--size WxH[xD] --rate HZ] [--json FILE [--overwrite]]
// FILE: a NIfTI, MetaImage or NRRD cine (io/VolumeFileReader.h), in the scene `phasecast render
// FILE` draws (fusion/DefaultScene: its camera and transfer function); without it the phantom.
// Exit codes as phasecast's (apps/ExitCode.h): 5 when the JSON could not be written.
// The VTK figures come from the separate phasecast-vtk-peer (apps/bench/vtkpeer).
#include "bench/BenchCli.h"
#include "bench/BenchScenes.h"
#include "bench/Benchmark.h"
#include "bench/LayoutBench.h"
#include "bench/RegistrationBench.h"
#include "bench/LiveBench.h"
#include "ExitCode.h"

#include "fusion/DefaultScene.h"
#include "io/VolumeFileReader.h"
#include "io/output/OutputFile.h"
#include "render/GlContext.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>

using namespace phasecast;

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

struct LiveArgs {
    double seconds = 10.0;
    std::string size, json;
    double rate = 0.0;
    bool overwrite = false;
};

CLI::App* addLiveCommand(CLI::App& app, LiveArgs& a) {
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

int runLive(const LiveArgs& a, const std::vector<bench::LiveCase>& cases) {
    const io::Overwrite overwrite = a.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    if (!a.json.empty()) io::checkOutputTarget(a.json, overwrite);
    auto context = render::HeadlessContext::create();
    render::requireGl45();
    std::printf("GL_RENDERER %s\nlive: OpenIGTLink over 127.0.0.1, uint8 frames, %.1f s a case\n", render::glRendererString().c_str(), a.seconds);
    nlohmann::json report = {{"renderer", render::glRendererString()}, {"context", context->description()}, {"cases", nlohmann::json::array()}};
    for (const bench::LiveCase& c : cases) {
        const bench::LiveCaseResult r = bench::runLiveCase(c);
        std::printf("%s\n", r.line().c_str());
        std::fflush(stdout);
        report["cases"].push_back(r.toJson());
    }
    if (!a.json.empty()) io::writeOutputFile(a.json, overwrite, report.dump(2) + "\n");
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"phasecast-gpu: ray-caster benchmark on the procedural beating-heart phantom or a volume file"};
    app.require_subcommand(1);
    auto* bench = app.add_subcommand("bench", "time static, beating and reupload playback");
    bench::PhantomBenchArgs args;
    bench::addPhantomBenchOptions(*bench, args);
    std::string input;
    auto* inputOption = bench->add_option("file", input, "a NIfTI, MetaImage or NRRD cine to bench instead of the phantom");
    inputOption->excludes(bench->get_option("--volume"))->excludes(bench->get_option("--phases"));
    bench->add_option("--modes", args.modes, "modes to time, comma-separated")
        ->delimiter(',')
        ->check(CLI::IsMember(bench::benchModes()));
    bool ceiling = false, fused = false;
    bench->add_flag("--ceiling", ceiling, "first measure the trilinear R16 fetch rate of the card");
    bool shading = false;
    bench->add_flag("--shading", shading, "also time static and beating with gradient shading on (shaded vs unshaded)");
    bool overwrite = false;
    bench->add_flag("--overwrite", overwrite, "replace an existing --json file");
    int usVolume = 96;
    bench->add_flag("--fused", fused, "add two ultrasound planes and a 3D ultrasound sequence to the MR");
    auto* usOption = bench->add_option("--us-volume", usVolume, "voxels per axis of the 3D ultrasound")->check(CLI::Range(8, 512));
    bool withoutMr = false;
    bench->add_flag("--without-mr", withoutMr,
                    "with --fused: the MR layer at opacity 0 (no brick of it occupied, so never fetched), the same step: "
                    "what the ultrasound alone costs in the fused march")
        ->needs("--fused");
    // The simulated ultrasound is placed on the phantom's heart: a file's heart is elsewhere.
    inputOption->excludes("--fused")->excludes(usOption);
    std::vector<std::string> tileNames;
    bench->add_option("--tiles", tileNames, "instead: static with each of these march work-group shapes, e.g. 8x8,16x16,32x4")
        ->delimiter(',');
    std::vector<ivec2> tiles;
    bool singleStep = false;
    bench->add_flag("--single-step", singleStep, "march one sample a loop iteration instead of two (the same picture)");
    bool noSkip = false;
    bench->add_flag("--no-skip", noSkip, "march every sample: no empty-space skipping");
    bench::BenchOptions o;
    LiveArgs liveArgs;
    CLI::App* live = addLiveCommand(app, liveArgs);
    std::vector<bench::LiveCase> liveCases;
    std::string layoutName;
    bench->add_option("--layout", layoutName, "instead: the layout's cost (1, 1x2, 2x2, 1+3, plane, cardiac) against the 3D view alone");
    auto* regmetric = app.add_subcommand("regmetric", "time the registration metric (MIND-SSC) on the GPU on a real MR-US pair");
    std::string regMr, regUs, regJson;
    bench::RegistrationBenchOptions regOptions;
    bool regOverwrite = false;
    regmetric->add_option("mr", regMr, "the MR (NIfTI, MetaImage or NRRD), e.g. Case24-T1.nii.gz")->required();
    regmetric->add_option("us", regUs, "the 3D ultrasound on the MR's world, e.g. Case24-US.nii.gz")->required();
    regmetric->add_option("--evaluations", regOptions.evaluations, "timed metric evaluations per level")->check(CLI::Range(1, 10000));
    regmetric->add_option("--planes", regOptions.planes, "resliced planes registered from a warm start")->check(CLI::Range(0, 1000));
    regmetric->add_flag("!--no-volume", regOptions.volume, "leave out the 3D registration (minutes on a software renderer)");
    regmetric->add_option("--json", regJson, "write the figures as JSON");
    regmetric->add_flag("--overwrite", regOverwrite, "replace an existing --json file");
    try {
        app.parse(argc, argv);
        if (regmetric->parsed()) {
            return phasecast::app::runCommand("phasecast-gpu", [&] {
                const io::Overwrite ow = regOverwrite ? io::Overwrite::Yes : io::Overwrite::No;
                if (!regJson.empty()) io::checkOutputTarget(regJson, ow);
                auto context = render::HeadlessContext::create();
                render::requireGl45();
                std::printf("GL_RENDERER %s\ncontext     %s\n", render::glRendererString().c_str(), context->description().c_str());
                const nlohmann::ordered_json figures = bench::runRegistrationBench(regMr, regUs, regOptions);
                if (!regJson.empty()) io::writeOutputFile(regJson, ow, figures.dump(2) + "\n");
                return 0;
            });
        }
        liveCases = liveArgs.size.empty() ? bench::liveCases(liveArgs.seconds)
                                          : std::vector<bench::LiveCase>{{parseLiveSize(liveArgs.size), liveArgs.rate, liveArgs.seconds}};
        o.size = bench::parseSize(args.size);
        for (const std::string& name : tileNames) {
            const ivec2 tile = bench::parseSize(name);
            if (tile.x * tile.y > 1024) throw CLI::ValidationError("--tiles", name + ": at most 1024 invocations a work group");
            tiles.push_back(tile);
        }
    } catch (const CLI::ParseError& e) {
        return phasecast::app::parseFailureExit(app, e);
    }
    o.frames = args.frames;
    o.ceiling = ceiling;
    o.pairedSteps = !singleStep;
    if (!args.modes.empty()) o.modes = args.modes;
    if (live->parsed()) return phasecast::app::runCommand("phasecast-gpu", [&] { return runLive(liveArgs, liveCases); });
    return phasecast::app::runCommand("phasecast-gpu", [&] {
        if (!args.json.empty()) io::checkOutputTarget(args.json, overwrite ? io::Overwrite::Yes : io::Overwrite::No);
        const auto t0 = std::chrono::steady_clock::now();
        std::string description;
        fusion::Scene scene = input.empty() ? bench::phantomMrScene(args.volume, args.phases) : fileScene(input, description);
        if (fused) scene = bench::withPhantomUltrasound(std::move(scene), usVolume);
        // Opacity 0, not hidden: a hidden layer would no longer set the step (Scene::stepMm).
        if (withoutMr) scene.volumes.front().opacity = 0.0;
        const auto t1 = std::chrono::steady_clock::now();
        if (input.empty())
            description = "phantom " + std::to_string(args.volume) + "^3 x " + std::to_string(args.phases) + " phases uint16" +
                          (fused ? " + 2 US planes + 3D US " + std::to_string(usVolume) + "^3" : "") +
                          (withoutMr ? " (MR at opacity 0)" : "");
        // The input is read before the GL context is made: a bad file is exit 3 on any machine.
        auto context = render::HeadlessContext::create();
        render::requireGl45();
        std::printf("GL_RENDERER %s\nGL_VERSION  %s\ncontext     %s\n", render::glRendererString().c_str(),
                    render::glVersionString().c_str(), context->description().c_str());
        bench::applyViewArgs(args, scene);
        scene.render.skipEmptySpace = !noSkip;
        if (!layoutName.empty()) {
            const auto layout = fusion::parseLayout(layoutName);
            if (!layout) throw std::invalid_argument("--layout expects 1, 1x2, 2x2, 1+3, plane or cardiac");
            const bench::LayoutCost cost = bench::runLayoutBenchmark(scene, *layout, o.size, args.frames);
            std::printf("%s", cost.table().c_str());
            if (!args.json.empty())
                io::writeOutputFile(args.json, overwrite ? io::Overwrite::Yes : io::Overwrite::No, cost.toJson().dump(2) + "\n");
            return 0;
        }
        if (!tiles.empty()) {
            nlohmann::json timed = nlohmann::json::array();
            std::printf("%s: static, march work-group shape against GPU ms (median of %d frames)\n", description.c_str(), o.frames);
            for (const ivec2 tile : tiles) {
                bench::BenchOptions t = o;
                t.tile = tile;
                t.modes = {"static"};
                const bench::ModeResult m = bench::runBenchmark(scene, t).modes.at(0);
                std::printf("  %3dx%-3d %8.3f ms GPU  %8.3f ms wall\n", tile.x, tile.y, m.medianGpuMs, m.medianWallMs);
                timed.push_back({{"tile", {tile.x, tile.y}}, {"medianGpuMs", m.medianGpuMs}, {"medianWallMs", m.medianWallMs}});
            }
            if (!args.json.empty())
                io::writeOutputFile(args.json, overwrite ? io::Overwrite::Yes : io::Overwrite::No,
                                    nlohmann::json{{"input", description}, {"renderer", render::glRendererString()}, {"tiles", timed}}.dump(2) + "\n");
            return 0;
        }
        if (shading) o.addShadedModes();
        bench::BenchReport report = bench::runBenchmark(scene, o);
        report.context = context->description();
        report.input = description;
        std::printf("%s, %s in %.2f s\n%s", description.c_str(), input.empty() ? "built" : "read",
                    std::chrono::duration<double>(t1 - t0).count(), report.table().c_str());
        if (!args.json.empty())
            io::writeOutputFile(args.json, overwrite ? io::Overwrite::Yes : io::Overwrite::No, report.toJson().dump(2) + "\n");
        return 0;
    });
}
