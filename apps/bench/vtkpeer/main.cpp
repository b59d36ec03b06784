// phasecast-vtk-peer: `bench --peer vtk`, VTK 9.1's vtkGPUVolumeRayCastMapper timed on the same
// phantom, view, step, transfer function and size as phasecast-gpu bench, on an EGL context this
// program owns. Prints the same table and JSON fields, plus the PSNR between VTK's picture and
// phasecast's of the first phase, and can write both pictures as PNG.
//   phasecast-vtk-peer bench [--peer vtk] [--size WxH] [--volume N] [--phases P] [--frames F]
//                            [--step S] [--modes vtk-static,vtk-swapped] [--json FILE]
//                            [--pictures DIR]
#include "PeerBenchmark.h"
#include "PngFile.h"

#include "bench/BenchCli.h"
#include "bench/BenchScenes.h"
#include "ExitCode.h"
#include "render/GlContext.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace phasecast;

namespace {

int cannotWrite(const std::string& path) {
    std::fprintf(stderr, "phasecast-vtk-peer: cannot write %s\n", path.c_str());
    return app::toInt(app::ExitCode::Output);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"phasecast-vtk-peer: VTK's GPU volume ray caster on phasecast-gpu's benchmark"};
    app.require_subcommand(1);
    auto* bench = app.add_subcommand("bench", "time vtk-static and vtk-swapped playback");
    bench::PhantomBenchArgs args;
    bench::addPhantomBenchOptions(*bench, args);
    std::string peer = "vtk", pictures;
    bench->add_option("--peer", peer, "the peer renderer")->check(CLI::IsMember({"vtk"}));
    bench->add_option("--modes", args.modes, "modes to time, comma-separated")
        ->delimiter(',')
        ->check(CLI::IsMember(bench::vtkPeerModes()));
    bench->add_option("--pictures", pictures, "write phasecast-frame0.png and vtk-frame0.png into this folder");
    bench::PeerOptions o;
    try {
        app.parse(argc, argv);
        o.size = bench::parseSize(args.size);
    } catch (const CLI::ParseError& e) {
        return phasecast::app::parseFailureExit(app, e);
    }
    o.frames = args.frames;
    if (!args.modes.empty()) o.modes = args.modes;
    return phasecast::app::runCommand("phasecast-vtk-peer", [&] {
        auto context = render::HeadlessContext::create();
        render::requireGl45();
        std::printf("GL_RENDERER %s\nGL_VERSION  %s\ncontext     %s\n", render::glRendererString().c_str(),
                    render::glVersionString().c_str(), context->description().c_str());
        const auto t0 = std::chrono::steady_clock::now();
        fusion::Scene scene = bench::phantomMrScene(args.volume, args.phases);
        const auto t1 = std::chrono::steady_clock::now();
        bench::applyViewArgs(args, scene);
        bench::PeerPictures frame0;
        bench::BenchReport report = bench::runVtkPeer(scene, o, [&] { context->makeCurrent(); }, frame0);
        report.context = context->description();
        std::printf("%s; phantom %d^3 x %d phases uint16 built in %.2f s\n%s", report.peer.c_str(), args.volume,
                    args.phases, std::chrono::duration<double>(t1 - t0).count(), report.table().c_str());
        if (!args.json.empty()) {
            std::ofstream out(args.json);
            out << report.toJson().dump(2) << "\n";
            if (!out.flush()) return cannotWrite(args.json);
        }
        if (!pictures.empty()) {
            std::error_code ec;
            std::filesystem::create_directories(pictures, ec);
            for (const auto& [name, image] : {std::pair{"phasecast-frame0.png", &frame0.phasecast},
                                              std::pair{"vtk-frame0.png", &frame0.vtk}}) {
                const std::string path = (std::filesystem::path(pictures) / name).string();
                if (!bench::writePng(*image, path)) return cannotWrite(path);
            }
        }
        return 0;
    });
}
