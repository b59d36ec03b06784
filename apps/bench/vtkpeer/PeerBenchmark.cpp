#include "PeerBenchmark.h"

#include "VtkVolumeView.h"

#include "fusion/SceneFrame.h"
#include "render/GlContext.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"
#include "render/gl/Query.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace phasecast::bench {

using namespace fusion;

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

double percentile90(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::size_t(0.9 * double(v.size() - 1) + 0.5)];
}

ModeResult timeMode(VtkVolumeView& view, const std::string& mode, const PeerOptions& o) {
    const bool swapped = mode == "vtk-swapped";
    const std::size_t phases = swapped ? view.frameCount() : 1;
    std::vector<render::gl::TimerQuery> queries;
    for (int i = 0; i < o.frames; ++i) queries.push_back(render::gl::TimerQuery::create());
    view.showFrame(0);
    std::vector<double> wallMs;
    for (int i = -o.warmup; i < o.frames; ++i) {
        const std::size_t k = std::size_t(i + o.warmup) % phases;
        const auto start = std::chrono::steady_clock::now();
        if (i >= 0) queries[std::size_t(i)].begin();
        if (swapped) view.showFrame(k);
        view.render();
        if (i >= 0) render::gl::TimerQuery::end();
        glFinish();
        const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (i >= 0) wallMs.push_back(wall);
    }
    std::vector<double> gpuMs;
    for (const auto& q : queries) gpuMs.push_back(q.milliseconds());
    ModeResult r;
    r.mode = mode;
    r.frames = o.frames;
    r.medianGpuMs = median(gpuMs);
    r.medianWallMs = median(wallMs);
    r.p90WallMs = percentile90(wallMs);
    r.fps = r.medianWallMs > 0 ? 1000.0 / r.medianWallMs : 0.0;
    return r;
}

}  // namespace

const std::vector<std::string>& vtkPeerModes() {
    static const std::vector<std::string> modes = {"vtk-static", "vtk-swapped"};
    return modes;
}

RgbaImage phasecastPicture(const Scene& scene, std::size_t k, ivec2 size) {
    render::GpuScene gpu;
    gpu.sync(scene);
    render::RayCaster caster;
    const double phi = scene.volumes.at(0).sequence->framePhases.at(k);
    return caster.render(scene, frameAt(scene, phi), gpu, size);
}

PictureDifference comparePictures(const RgbaImage& a, const RgbaImage& b) {
    PictureDifference d;
    if (a.width != b.width || a.height != b.height) return d;
    const auto psnr = [](double squaredError, double channels) {
        if (channels == 0.0 || squaredError == 0.0) return std::numeric_limits<double>::infinity();
        return 10.0 * std::log10(255.0 * 255.0 * channels / squaredError);
    };
    double all = 0.0, fore = 0.0;
    std::size_t foreground = 0;
    const std::size_t n = std::size_t(a.width) * std::size_t(a.height);
    for (std::size_t i = 0; i < n; ++i) {
        double se = 0.0;
        bool lit = false;
        for (int c = 0; c < 3; ++c) {
            const double e = double(a.pixels[i * 4 + c]) - double(b.pixels[i * 4 + c]);
            se += e * e;
            lit = lit || a.pixels[i * 4 + c] != 0 || b.pixels[i * 4 + c] != 0;
        }
        all += se;
        if (lit) {
            fore += se;
            ++foreground;
        }
    }
    d.psnrDb = psnr(all, double(n * 3));
    d.foregroundPsnrDb = psnr(fore, double(foreground * 3));
    d.foregroundFraction = double(foreground) / double(n);
    return d;
}

BenchReport runVtkPeer(const Scene& scene, const PeerOptions& o, std::function<void()> makeCurrent,
                       PeerPictures& pictures) {
    BenchReport report;
    report.renderer = render::glRendererString();
    report.version = render::glVersionString();
    report.size = o.size;
    report.peer = VtkVolumeView::version();
    report.stepMm = scene.stepMm();
    report.samplesPerFrame = estimateVolumeSamples(scene, o.size);
    // Ours first, before VTK has touched the context; its textures are freed before VTK's.
    pictures.phasecast = phasecastPicture(scene, 0, o.size);

    VtkVolumeView view(scene, o.size, std::move(makeCurrent));
    view.showFrame(0);
    view.render();
    pictures.vtk = view.read();
    const PictureDifference d = comparePictures(pictures.vtk, pictures.phasecast);
    report.psnrAgainstPhasecastDb = d.psnrDb;
    report.foregroundPsnrAgainstPhasecastDb = d.foregroundPsnrDb;
    report.foregroundFraction = d.foregroundFraction;
    for (const std::string& mode : o.modes) {
        report.modes.push_back(timeMode(view, mode, o));
        const ModeResult& r = report.modes.back();
        std::fprintf(stderr, "  %-11s median GPU %.3f ms, wall %.3f ms (%.1f FPS)\n", mode.c_str(), r.medianGpuMs,
                     r.medianWallMs, r.fps);
    }
    return report;
}

}  // namespace phasecast::bench
