#include "RenderJob.h"

#include "MovieExport.h"

#include "fusion/SceneFrame.h"
#include "io/InputError.h"
#include "io/PngWriter.h"
#include "render/GlContext.h"
#include "annotations/AnnotatedView.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace phasecast::app {

namespace {
constexpr std::array<const char*, 5> Layouts{"1", "1x2", "2x2", "1+3", "plane"};
constexpr std::array<const char*, 6> SliceViews{"3d", "axial", "coronal", "sagittal", "oblique", "acquired"};

bool isViewName(const std::string& v) {
    if (std::find(SliceViews.begin(), SliceViews.end(), v) != SliceViews.end()) return true;
    // plane:N, N a plane modality's index
    if (v.rfind("plane:", 0) != 0 || v.size() == 6) return false;
    return std::all_of(v.begin() + 6, v.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A 32-bit mix (the finaliser of MurmurHash3): neighbouring phases get unrelated seeds.
std::uint32_t mixSeed(std::uint32_t seed, std::uint32_t phase) {
    std::uint32_t h = seed ^ (phase * 0x9e3779b9u);
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The modality whose frames the phases count (fusion::Scene::referenceSequence); a scene with
// none is refused before this is reached.
const fusion::VolumeSequence& referenceSequence(const fusion::Scene& scene) {
    const fusion::VolumeSequence* s = scene.referenceSequence();
    if (!s) throw std::invalid_argument("a scene without a volume or plane modality has no phases");
    return *s;
}
}  // namespace

void checkLayoutNames(const std::string& layout, const std::vector<std::string>& views) {
    if (!layout.empty() && std::find(Layouts.begin(), Layouts.end(), layout) == Layouts.end())
        throw UsageError("layout: expected one of 1, 1x2, 2x2, 1+3, plane; got '" + layout + "'");
    for (const auto& v : views)
        if (!isViewName(v))
            throw UsageError("views: expected 3d, plane:N, axial, coronal, sagittal, oblique or acquired; got '" + v + "'");
}

void checkDrawable(const RenderRequest& request) {
    checkLayoutNames(request.layout, request.views);
    // The views and layouts of issue 8 are not in this build: refuse rather than hand back a 3D
    // picture under another name.
    if (!request.layout.empty() && request.layout != "1")
        throw UsageError("layout '" + request.layout + "' is not available in this build: only the 3D view (layout 1)");
    for (const auto& v : request.views)
        if (v != "3d") throw UsageError("view '" + v + "' is not available in this build: only the 3D view (3d)");
}

void applyStandardView(fusion::Scene& scene, const std::string& view) {
    if (view.empty()) return;
    const auto [lo, hi] = scene.worldBounds();
    for (int v = 0; v < 6; ++v)
        if (view == fusion::anatomicalViewName(fusion::AnatomicalView(v))) {
            scene.camera = fusion::Camera::standardView(fusion::AnatomicalView(v), lo, hi, scene.camera.fovYDegrees);
            return;
        }
    throw UsageError("view: expected anterior, posterior, left, right, superior or inferior; got '" + view + "'");
}

KeyFrames keyFrames(const fusion::Scene& scene) {
    const fusion::VolumeSequence& s = referenceSequence(scene);
    KeyFrames k{s.endDiastoleFrame, s.endSystoleFrame};
    // A gated DICOM series is triggered on the R wave, which is end-diastole by definition;
    // DICOM stores no end-systole.
    if (k.endDiastole < 0 && s.phaseSource == fusion::PhaseSource::TriggerTime && !s.framePhases.empty()) {
        const auto distance = [](double p) { return std::min(p, 1.0 - p); };
        k.endDiastole = int(std::min_element(s.framePhases.begin(), s.framePhases.end(),
                                             [&](double a, double b) { return distance(a) < distance(b); }) -
                            s.framePhases.begin());
    }
    return k;
}

std::vector<std::size_t> selectPhases(const fusion::Scene& scene, const std::string& phases) {
    const std::size_t frames = scene.referenceFrameCount();
    return parsePhases(phases, frames, keyFrames(scene));
}

std::filesystem::path phasePictureName(std::size_t frame) {
    char name[32];
    std::snprintf(name, sizeof name, "phase_%03zu.png", frame);
    return name;
}

RenderResult renderScene(const fusion::Scene& sceneIn, const RenderRequest& request, const std::filesystem::path& outDir,
                         ConsoleProgress& progress) {
    namespace fs = std::filesystem;
    checkDrawable(request);
    fusion::Scene scene = sceneIn;
    if (request.jitter) scene.render.jitter = *request.jitter;
    if (request.jitterSeed) scene.render.jitterSeed = *request.jitterSeed;

    // Everything that can be refused is refused before the upload.
    std::vector<std::size_t> phases;
    std::vector<fs::path> targets;
    if (request.pictures) {
        phases = selectPhases(scene, request.phases);
        std::error_code ec;
        fs::create_directories(outDir, ec);
        if (!fs::is_directory(outDir)) throw io::InputError(outDir, "--out", "cannot create the output folder");
        for (std::size_t k : phases) {
            targets.push_back(outDir / phasePictureName(k));
            if (request.overwrite == io::Overwrite::No && fs::exists(targets.back()))
                throw io::InputError(targets.back(), "", "exists already; not overwriting it (pass --overwrite)");
        }
    }
    std::unique_ptr<MovieExport> movie;
    if (!request.movie.empty()) {
        MovieRequest m;
        m.file = request.movie;
        m.cycles = request.cycles;
        m.fps = request.fps;
        m.size = request.size;
        m.overwrite = request.overwrite;
        m.annotations = request.annotations;
        movie = std::make_unique<MovieExport>(scene, m);  // refuses an existing file here
    }

    RenderResult result;
    render::requireGl45();
    const auto uploadStarted = std::chrono::steady_clock::now();
    render::GpuScene gpu(request.gpuBudgetBytes);
    gpu.sync(scene, [&](std::size_t done, std::size_t total) { progress(double(done) / total, "uploading to the GPU"); });
    glFinish();
    progress.finish();
    result.uploadSeconds = secondsSince(uploadStarted);
    result.uploadedFrames = gpu.uploadCount();
    result.gpuMiB = gpu.gpuBytes() / 1048576.0;

    const auto renderStarted = std::chrono::steady_clock::now();
    render::RayCaster caster;
    annotations::AnnotatedView view(request.annotations);
    const fusion::VolumeSequence& reference = referenceSequence(scene);
    for (std::size_t i = 0; i < phases.size(); ++i) {
        if (request.jitterSeed) scene.render.jitterSeed = mixSeed(*request.jitterSeed, std::uint32_t(phases[i]));
        const double phi = reference.framePhases[phases[i]];
        const fusion::SceneFrame frame = fusion::frameAt(scene, phi);
        gpu.prefetch(scene, frame, 1);  // a streamed sequence's frame is waited for: exports are exact
        gpu.finishStreaming();
        const fusion::RgbaImage image = view.render(caster, scene, frame, gpu, request.size);
        io::writePng(image, targets[i], request.overwrite);
        result.written.push_back(targets[i]);
        progress(double(i + 1) / phases.size(), "rendering phases");
    }
    progress.finish();
    if (movie) {
        while (movie->step(caster, gpu)) progress(movie->progress(), "rendering the movie");
        progress.finish();
        result.written.push_back(movie->finish());
        result.moviePngSequence = movie->isPngSequence();
        result.movieFrames = movie->frameCount();
    }
    result.renderSeconds = secondsSince(renderStarted);
    return result;
}

}  // namespace phasecast::app
