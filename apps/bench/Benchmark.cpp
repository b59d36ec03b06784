#include "bench/Benchmark.h"

#include "fusion/PhaseMapping.h"
#include "fusion/SceneFrame.h"
#include "render/GlContext.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"
#include "render/gl/Framebuffer.h"
#include "render/gl/Query.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

namespace phasecast::bench {

using namespace fusion;

namespace {

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::size_t(p * double(v.size() - 1) + 0.5)];
}

// Volume samples the march takes per frame, without early termination: the sum over pixels
// and volumes of (ray length inside that volume's box) / step. Estimated on every 4th pixel.
double estimateSamples(const Scene& scene, ivec2 size) {
    const SceneFrame frame = frameAt(scene, 0.0);
    const RayBasis basis = scene.camera.rayBasis(double(size.x) / size.y);
    const double step = scene.stepMm();
    double total = 0.0;
    const int stride = 4;
    for (int y = 0; y < size.y; y += stride)
        for (int x = 0; x < size.x; x += stride) {
            const dvec2 ndc((x + 0.5) / size.x * 2 - 1, (y + 0.5) / size.y * 2 - 1);
            const dvec3 dir = glm::normalize(basis.forward + ndc.x * basis.rightStep + ndc.y * basis.upStep);
            for (const auto& v : frame.volumes) {
                const dvec3 o = transformPoint(v.textureFromWorld, basis.eye), d = transformVector(v.textureFromWorld, dir);
                const dvec3 a = -o / d, b = (dvec3(1.0) - o) / d;
                const double e = std::max({std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z), 0.0});
                const double l = std::min({std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)});
                if (e < l) total += (l - e) / step;  // this volume's own stretch of the ray
            }
        }
    return total * stride * stride;
}

}  // namespace

BenchReport runBenchmark(const Scene& sceneIn, const BenchOptions& o) {
    BenchReport report;
    report.renderer = render::glRendererString();
    report.version = render::glVersionString();
    report.size = o.size;
    report.stepMm = sceneIn.stepMm();
    report.samplesPerFrame = estimateSamples(sceneIn, o.size);

    render::gl::Framebuffer target(o.size.x, o.size.y);
    render::RayCaster caster;
    std::vector<render::gl::TimerQuery> queries;
    for (int i = 0; i < o.frames; ++i) queries.push_back(render::gl::TimerQuery::create());

    for (const std::string& name : o.modes) {
        const bool shaded = name.ends_with("-shaded");
        const std::string mode = shaded ? name.substr(0, name.size() - 7) : name;
        Scene scene = sceneIn;
        for (auto& v : scene.volumes) v.shading.enabled = shaded;
        const VolumeSequence* source = scene.volumes.empty() ? nullptr : scene.volumes[0].sequence.get();
        std::vector<std::shared_ptr<const VolumeSequence>> sources;  // every volume layer's frames
        for (const auto& v : sceneIn.volumes) sources.push_back(v.sequence);
        if (mode == "reupload") {
            // One texture per volume layer; its contents replaced from host memory every frame.
            for (auto& v : scene.volumes) {
                auto single = std::make_shared<VolumeSequence>(*v.sequence);
                single->frames = {v.sequence->frames[0]};
                single->setEvenPhases();
                v.sequence = single;
            }
        }
        render::GpuScene gpu;
        gpu.sync(scene);
        report.gpuBytes = std::max(report.gpuBytes, gpu.gpuBytes());
        const std::size_t phases = source ? source->frameCount() : 1;
        target.bindForDrawing();
        std::vector<double> gpuMs, wallMs;
        for (int i = -o.warmup; i < o.frames; ++i) {
            const std::size_t k = std::size_t(i + o.warmup) % phases;
            const double phi = mode == "static" ? 0.0 : (source ? source->framePhases[k] : 0.0);
            const SceneFrame frame = frameAt(scene, phi);
            const auto start = std::chrono::steady_clock::now();
            if (i >= 0) queries[std::size_t(i)].begin();
            if (mode == "reupload")
                for (std::size_t v = 0; v < scene.volumes.size(); ++v) {
                    const VolumeSequence& all = *sources[v];
                    const std::size_t frameOfLayer = nearestFrame(all.framePhases, source ? source->framePhases[k] : 0.0);
                    gpu.overwriteVolumeFrame(scene.volumes[v], 0, all.frames[frameOfLayer]->data());
                }
            caster.march(scene, frame, gpu, target, {{0, 0}, o.size});
            if (i >= 0) render::gl::TimerQuery::end();
            glFinish();
            const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            if (i >= 0) wallMs.push_back(wall);
        }
        for (int i = 0; i < o.frames; ++i) gpuMs.push_back(queries[std::size_t(i)].milliseconds());
        ModeResult r;
        r.mode = name;
        r.frames = o.frames;
        r.medianGpuMs = percentile(gpuMs, 0.5);
        r.medianWallMs = percentile(wallMs, 0.5);
        r.p90WallMs = percentile(wallMs, 0.9);
        r.fps = r.medianWallMs > 0 ? 1000.0 / r.medianWallMs : 0.0;
        report.modes.push_back(r);
        std::fprintf(stderr, "  %-14s median GPU %.3f ms, wall %.3f ms (%.1f FPS)\n", name.c_str(), r.medianGpuMs,
                     r.medianWallMs, r.fps);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return report;
}

double BenchReport::gpuRatio(const std::string& mode, const std::string& over) const {
    const auto find = [&](const std::string& m) -> const ModeResult* {
        for (const auto& r : modes)
            if (r.mode == m) return &r;
        return nullptr;
    };
    const ModeResult *a = find(mode), *b = find(over);
    return a && b && b->medianGpuMs > 0 ? a->medianGpuMs / b->medianGpuMs : 0.0;
}

nlohmann::json BenchReport::toJson() const {
    nlohmann::json j;
    j["renderer"] = renderer;
    j["glVersion"] = version;
    j["context"] = context;
    j["size"] = {size.x, size.y};
    j["gpuTextureBytes"] = gpuBytes;
    j["stepMm"] = stepMm;
    j["volumeSamplesPerFrameNoTermination"] = samplesPerFrame;
    for (const auto& m : modes) {
        j["modes"][m.mode] = {{"medianGpuMs", m.medianGpuMs}, {"medianWallMs", m.medianWallMs},
                              {"p90WallMs", m.p90WallMs}, {"fps", m.fps}, {"frames", m.frames}};
    }
    for (const char* m : {"static", "beating"})
        if (const double r = gpuRatio(std::string(m) + "-shaded", m); r > 0) j["shadedOverUnshadedGpu"][m] = r;
    return j;
}

std::string BenchReport::table() const {
    std::ostringstream s;
    s << "renderer: " << renderer << " (" << version << ")\n";
    s << "size " << size.x << "x" << size.y << ", step " << stepMm << " mm, textures " << (gpuBytes >> 20) << " MiB, "
      << samplesPerFrame / 1e6 << " M volume samples/frame before early termination\n";
    s << "mode            GPU ms   wall ms   p90 ms    FPS\n";
    char line[160];
    for (const auto& m : modes) {
        std::snprintf(line, sizeof line, "%-14s %7.3f  %8.3f  %7.3f  %6.1f\n", m.mode.c_str(), m.medianGpuMs, m.medianWallMs,
                      m.p90WallMs, m.fps);
        s << line;
    }
    for (const char* m : {"static", "beating"})
        if (const double r = gpuRatio(std::string(m) + "-shaded", m); r > 0) {
            std::snprintf(line, sizeof line, "shading costs %.2fx unshaded (%s, GPU time)\n", r, m);
            s << line;
        }
    return s.str();
}

}  // namespace phasecast::bench
