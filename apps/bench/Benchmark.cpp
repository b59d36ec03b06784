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
#include <cmath>
#include <cstdio>
#include <sstream>
#include <thread>

namespace phasecast::bench {

using namespace fusion;

namespace {

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::size_t(p * double(v.size() - 1) + 0.5)];
}

}  // namespace

double estimateVolumeSamples(const Scene& scene, ivec2 size) {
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

BenchReport runBenchmark(const Scene& sceneIn, const BenchOptions& o) {
    BenchReport report;
    report.renderer = render::glRendererString();
    report.version = render::glVersionString();
    report.size = o.size;
    report.stepMm = sceneIn.stepMm();
    report.samplesPerFrame = estimateVolumeSamples(sceneIn, o.size);
    if (o.ceiling) {
        report.ceiling = measureFetchCeiling(o.size, o.frames);
        const FetchCeiling& c = *report.ceiling;
        std::fprintf(stderr, "  ceiling   median GPU %.3f ms, wall %.3f ms, %.1f G trilinear R16 fetches/s\n",
                     c.medianGpuMs, c.medianWallMs, c.samplesPerSecond() * 1e-9);
    }

    render::gl::Framebuffer target(o.size.x, o.size.y);
    render::RayCaster caster;
    caster.setPairedSteps(o.pairedSteps);
    caster.setTile(o.tile);
    report.textureAccess = caster.textureAccess() == render::TextureAccess::Bindless ? "bindless handles" : "texture units";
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
            // Such a renderer has no per-frame brick occupancy either: it marches every sample.
            scene.render.skipEmptySpace = false;
            for (auto& v : scene.volumes) {
                auto single = std::make_shared<VolumeSequence>(*v.sequence);
                single->frames = {v.sequence->frames[0]};
                single->setEvenPhases();
                v.sequence = single;
            }
        }
        // `streamed`: the GPU budget is a quarter of the MR sequence, which then streams through
        // a ring of frame textures filled ahead of playback. `streamed` asks for the next phase
        // every frame, as fast as the card draws; `streamed-paced` plays as the viewer does, a
        // 60 Hz display showing a heart at 72 beats a minute (the phase from the frame's time), so
        // that its count of frames drawn from a neighbouring phase is the one a user would see.
        // `beating-paced` is the resident sequence played at that pace: the baseline of
        // `streamed-paced`, since a card that idles most of each 16.7 ms display frame may lower
        // its clocks, which the per-frame times of both then show alike.
        const bool paced = mode.ends_with("-paced");
        const bool streamed = mode == "streamed" || mode == "streamed-paced";
        constexpr double DisplayHz = 60.0, HeartBpm = 72.0;
        const std::size_t quarter = source ? source->bytesPerFrame() * source->frameCount() / 4 : 0;
        render::GpuScene gpu(streamed ? quarter : 0);
        gpu.sync(scene);
        std::size_t substituted = 0;
        report.gpuBytes = std::max(report.gpuBytes, gpu.gpuBytes());
        const std::size_t phases = mode == "static" || !source ? 1 : source->frameCount();
        // Readies the GPU for reference phase k (re-uploading in `reupload`) and gives its frame.
        const auto showPhase = [&](std::size_t k) {
            const double phi = mode == "static" ? 0.0 : (source ? source->framePhases[k] : 0.0);
            if (mode == "reupload")
                for (std::size_t v = 0; v < scene.volumes.size(); ++v) {
                    const VolumeSequence& all = *sources[v];
                    const std::size_t frameOfLayer = nearestFrame(all.framePhases, phi);
                    gpu.overwriteVolumeFrame(scene.volumes[v], 0, all.frames[frameOfLayer]->data());
                }
            return frameAt(scene, phi);
        };
        target.bindForDrawing();
        std::vector<double> gpuMs, wallMs;
        for (int i = -o.warmup; i < o.frames; ++i) {
            std::size_t k = std::size_t(i + o.warmup) % phases;
            if (paced && source)
                k = nearestFrame(source->framePhases, std::fmod(double(i + o.warmup) / DisplayHz * HeartBpm / 60.0, 1.0));
            const auto start = std::chrono::steady_clock::now();
            if (i >= 0) queries[std::size_t(i)].begin();
            const SceneFrame frame = showPhase(k);
            if (streamed && !frame.volumes.empty()) {
                gpu.prefetch(scene, frame, 1);
                if (i >= 0 && gpu.volumeFrame(scene.volumes[0], frame.volumes[0].frames.a).substituted()) ++substituted;
            }
            caster.march(scene, frame, gpu, target, {{0, 0}, o.size});
            if (i >= 0) render::gl::TimerQuery::end();
            glFinish();
            const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            if (i >= 0) wallMs.push_back(wall);
            if (paced) std::this_thread::sleep_until(start + std::chrono::duration<double>(1.0 / DisplayHz));
        }
        for (int i = 0; i < o.frames; ++i) gpuMs.push_back(queries[std::size_t(i)].milliseconds());
        ModeResult r;
        r.mode = name;
        r.frames = o.frames;
        r.medianGpuMs = percentile(gpuMs, 0.5);
        r.medianWallMs = percentile(wallMs, 0.5);
        r.p90WallMs = percentile(wallMs, 0.9);
        r.fps = r.medianWallMs > 0 ? 1000.0 / r.medianWallMs : 0.0;
        r.substitutedFrames = substituted;
        // Counted after the timing (the counting variant is slower): the mean over the phases
        // the mode cycles through, since the work per picture changes with the phase.
        for (std::size_t k = 0; k < phases; ++k) {
            const render::RayCaster::MarchCounts c = caster.countMarch(scene, showPhase(k), gpu, o.size);
            r.countedSamples += double(c.samples) / double(phases);
            r.visibleSamples += double(c.visibleSamples) / double(phases);
            r.brickVisits += double(c.brickVisits) / double(phases);
            r.volumeFetches += double(c.volumeFetches) / double(phases);
        }
        report.modes.push_back(r);
        std::fprintf(stderr, "  %-14s median GPU %.3f ms, wall %.3f ms (%.1f FPS), %.1f M samples, %.1f M volume fetches%s\n",
                     name.c_str(), r.medianGpuMs, r.medianWallMs, r.fps, r.countedSamples * 1e-6, r.volumeFetches * 1e-6,
                     streamed ? (", " + std::to_string(substituted) + " frames drawn from a neighbouring phase").c_str() : "");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return report;
}

const std::vector<std::string>& benchModes() {
    static const std::vector<std::string> modes = {"static", "beating", "reupload", "streamed", "beating-paced", "streamed-paced",
                                                   "static-shaded", "beating-shaded"};
    return modes;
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
    j["drawnBy"] = peer.empty() ? "phasecast" : peer;
    if (!textureAccess.empty()) j["textureAccess"] = textureAccess;
    if (!input.empty()) j["input"] = input;
    j["size"] = {size.x, size.y};
    j["gpuTextureBytes"] = gpuBytes;
    j["stepMm"] = stepMm;
    j["volumeSamplesPerFrameNoTermination"] = samplesPerFrame;
    if (ceiling)
        j["ceiling"] = {{"gSamplesPerSecond", ceiling->samplesPerSecond() * 1e-9}, {"medianGpuMs", ceiling->medianGpuMs},
                        {"medianWallMs", ceiling->medianWallMs},
                        {"clock", ceiling->timedOnGpu() ? "GPU timer query" : "wall (the timer query missed the dispatch)"},
                        {"samplesPerInvocation", ceiling->samplesPerInvocation}, {"texture", "R16 3D, trilinear"},
                        {"textureSize", ceiling->volume}, {"size", {ceiling->size.x, ceiling->size.y}},
                        {"frames", ceiling->frames}};
    if (psnrAgainstPhasecastDb)
        j["pictureAgainstPhasecast"] = {{"psnrDb", *psnrAgainstPhasecastDb},
                                        {"foregroundPsnrDb", foregroundPsnrAgainstPhasecastDb.value_or(0.0)},
                                        {"foregroundFraction", foregroundFraction},
                                        {"frame", 0},
                                        {"what", "RGB PSNR of the peer's picture against phasecast's, same frame and view"}};
    for (const auto& m : modes) {
        nlohmann::json& e = j["modes"][m.mode];
        e = {{"medianGpuMs", m.medianGpuMs}, {"medianWallMs", m.medianWallMs},
             {"p90WallMs", m.p90WallMs}, {"fps", m.fps}, {"frames", m.frames}};
        if (m.countedSamples > 0) {
            e["countedSamples"] = m.countedSamples;
            e["visibleSamples"] = m.visibleSamples;
            e["volumeFetches"] = m.volumeFetches;
            e["brickVisits"] = m.brickVisits;
            e["gSamplesPerSecond"] = m.samplesPerSecond() * 1e-9;
            if (ceiling && ceiling->samplesPerSecond() > 0)
                e["fractionOfCeiling"] = m.samplesPerSecond() / ceiling->samplesPerSecond();
        }
        if (m.mode.starts_with("streamed")) e["substitutedFrames"] = m.substitutedFrames;
    }
    for (const char* m : {"static", "beating"})
        if (const double r = gpuRatio(std::string(m) + "-shaded", m); r > 0) j["shadedOverUnshadedGpu"][m] = r;
    return j;
}

std::string BenchReport::table() const {
    std::ostringstream s;
    s << "renderer: " << renderer << " (" << version << ")\n";
    if (!peer.empty()) s << "drawn by: " << peer << "\n";
    if (!textureAccess.empty()) s << "textures: " << textureAccess << "\n";
    s << "size " << size.x << "x" << size.y << ", step " << stepMm << " mm, ";
    if (gpuBytes > 0) s << "textures " << (gpuBytes >> 20) << " MiB, ";
    s << samplesPerFrame / 1e6 << " M volume samples/frame before early termination\n";
    char line[200];
    if (ceiling) {
        std::snprintf(line, sizeof line, "ceiling: %.2f G trilinear R16 fetches/s (%d per invocation, %.3f ms %s)\n",
                      ceiling->samplesPerSecond() * 1e-9, ceiling->samplesPerInvocation,
                      ceiling->timedOnGpu() ? ceiling->medianGpuMs : ceiling->medianWallMs,
                      ceiling->timedOnGpu() ? "GPU" : "wall");
        s << line;
    }
    if (psnrAgainstPhasecastDb) {
        std::snprintf(line, sizeof line,
                      "picture: PSNR %.2f dB against phasecast's of the same frame (%.2f dB over the %.1f %% foreground)\n",
                      *psnrAgainstPhasecastDb, foregroundPsnrAgainstPhasecastDb.value_or(0.0), 100.0 * foregroundFraction);
        s << line;
    }
    s << "mode              GPU ms   wall ms   p90 ms    FPS  M samples  G samples/s  of ceiling\n";
    for (const auto& m : modes) {
        std::snprintf(line, sizeof line, "%-16s %7.3f  %8.3f  %7.3f  %6.1f", m.mode.c_str(), m.medianGpuMs,
                      m.medianWallMs, m.p90WallMs, m.fps);
        s << line;
        if (m.countedSamples > 0) {
            std::snprintf(line, sizeof line, "  %9.2f  %11.2f", m.countedSamples * 1e-6, m.samplesPerSecond() * 1e-9);
            s << line;
            if (ceiling && ceiling->samplesPerSecond() > 0) {
                std::snprintf(line, sizeof line, "  %9.1f %%", 100.0 * m.samplesPerSecond() / ceiling->samplesPerSecond());
                s << line;
            }
        }
        s << "\n";
    }
    for (const char* m : {"static", "beating"})
        if (const double r = gpuRatio(std::string(m) + "-shaded", m); r > 0) {
            std::snprintf(line, sizeof line, "shading costs %.2fx unshaded (%s, GPU time)\n", r, m);
            s << line;
        }
    return s.str();
}

}  // namespace phasecast::bench
