#include "RenderJob.h"

#include "render/SceneFit.h"
#include "Log.h"
#include "MovieExport.h"
#include "ProgressiveLoad.h"

#include "fusion/CardiacEvents.h"
#include "fusion/DefaultScene.h"
#include "fusion/PhaseMapping.h"
#include "fusion/SceneFrame.h"
#include "io/InputError.h"
#include "io/video/MovieWriter.h"
#include "io/video/PngWriter.h"
#include "render/CurrentContext.h"
#include "render/GlContext.h"
#include "annotations/AnnotatedView.h"
#include "render/GpuScene.h"
#include "render/LayoutRenderer.h"
#include "fusion/SliceDrawing.h"
#include "fusion/VolumePadding.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>

namespace phasecast::app {

namespace {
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

void checkDrawable(const RenderRequest& request) {
    checkLayoutNames(request.layout, request.views);
    if (!request.layout.empty() && !request.views.empty()) throw UsageError("give a layout or views, not both");
    if (!request.movie.empty() && !io::isMovieFileName(request.movie))
        throw UsageError(std::string("--movie: expected a file ending in ") + io::movieFileExtensions() + "; got '" +
                         request.movie.string() + "'");
    if (!request.views.empty() && !request.movie.empty()) throw UsageError("views write pictures; a movie takes a layout");
}

void applyStandardView(fusion::Scene& scene, const std::string& view) {
    if (view.empty()) return;
    const auto [lo, hi] = scene.worldBounds(fusion::Scene::BoundsOf::Signal);  // as the default camera is fitted
    for (int v = 0; v < 6; ++v)
        if (view == fusion::anatomicalViewName(fusion::AnatomicalView(v))) {
            scene.camera = fusion::Camera::standardView(fusion::AnatomicalView(v), lo, hi, scene.camera.fovYDegrees);
            return;
        }
    throw UsageError("view: expected anterior, posterior, left, right, superior or inferior; got '" + view + "'");
}

namespace {
// The scene's own state of a view (zoom, pan, oblique orientation) when it has one.
fusion::ViewState stateOf(const fusion::Scene& scene, const fusion::ViewSpec& spec) {
    for (const fusion::ViewState& v : scene.workspace.views)
        if (v.spec == spec) return v;
    fusion::ViewState v;
    v.spec = spec;
    return v;
}

void checkPlaneViews(const fusion::Scene& scene, const std::vector<fusion::ViewState>& views) {
    for (const auto& v : views)
        if (v.spec.kind == fusion::ViewKind::Plane &&
            (v.spec.plane >= int(scene.planes.size()) || !scene.planes[std::size_t(v.spec.plane)].visible))
            throw UsageError("view " + v.spec.name() + ": the scene has " + std::to_string(scene.planes.size()) +
                             " ultrasound plane(s)" + (v.spec.plane < int(scene.planes.size()) ? " and this one is hidden" : ""));
}
}  // namespace

KeyFrames keyFrames(const fusion::Scene& scene) {
    const fusion::VolumeSequence& s = referenceSequence(scene);
    // The events the viewer tags (fusion/CardiacEvents: the scene's phases, the data's frames,
    // gating), as the reference frames shown at them.
    const fusion::CardiacEventPhases events = fusion::cardiacEventPhases(scene);
    const auto frameAt = [&](const std::optional<double>& phase) {
        return phase && !s.framePhases.empty() ? int(fusion::nearestFrame(s.framePhases, *phase)) : -1;
    };
    return {frameAt(events.endDiastole), frameAt(events.endSystole)};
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

namespace {
namespace fs = std::filesystem;

// The scene as the request draws it: its jitter, and a layout named by the request with its
// own views.
fusion::Scene requestedScene(const fusion::Scene& sceneIn, const RenderRequest& request) {
    fusion::Scene scene = sceneIn;
    if (request.jitter) scene.render.jitter = *request.jitter;
    if (request.jitterSeed) scene.render.jitterSeed = *request.jitterSeed;
    if (!request.layout.empty()) {
        // A layout named by the request shows its own views, and a default camera the layout's
        // (the 3D view oriented as the layout's slices: fusion::layoutCamera).
        fusion::applyLayout(scene, *fusion::parseLayout(request.layout));
    }
    return scene;
}

// --views: one picture per view per phase, each the scene with that view alone (none without
// --views); every plane view, of these or of the scene's layout, must show a visible plane.
std::vector<fusion::Scene> singleViewScenes(const fusion::Scene& scene, const RenderRequest& request) {
    std::vector<fusion::Scene> single;
    for (const std::string& name : request.views) {
        fusion::Scene s = scene;
        s.workspace.layout = fusion::LayoutKind::Single;
        s.workspace.views = {stateOf(scene, *fusion::ViewSpec::parse(name))};
        single.push_back(std::move(s));
    }
    for (const fusion::Scene& s : single.empty() ? std::vector<fusion::Scene>{scene} : single)
        checkPlaneViews(s, fusion::slotViews(s.workspace, s.planes.size()));
    return single;
}

// The phases to draw and their pictures, [view][phase] (one composed picture per phase without
// --views); each target is refused here, before the first is rendered.
struct PicturePlan {
    std::vector<std::size_t> phases;
    std::vector<std::vector<fs::path>> targets;
};

PicturePlan planPictures(const fusion::Scene& scene, const RenderRequest& request, const fs::path& outDir) {
    PicturePlan plan;
    if (!request.pictures) return plan;
    plan.phases = selectPhases(scene, request.phases);
    std::vector<fs::path> folders;
    if (request.views.empty()) folders.push_back(outDir);
    for (const std::string& name : request.views) folders.push_back(outDir / fusion::ViewSpec::parse(name)->fileName());
    for (const fs::path& folder : folders) {
        io::makeOutputFolder(folder);
        plan.targets.emplace_back();
        for (std::size_t k : plan.phases) {
            plan.targets.back().push_back(folder / phasePictureName(k));
            io::checkOutputTarget(plan.targets.back().back(), request.overwrite);
        }
    }
    return plan;
}

std::unique_ptr<MovieExport> openMovie(const fusion::Scene& scene, const RenderRequest& request) {
    if (request.movie.empty()) return nullptr;
    MovieRequest m;
    m.file = request.movie;
    m.cycles = request.cycles;
    m.fps = request.fps;
    m.size = request.size;
    m.overwrite = request.overwrite;
    m.annotations = request.annotations;
    return std::make_unique<MovieExport>(scene, m);  // refuses an existing file here
}

// The scene's frames on the GPU; those of a progressive load join as they arrive. Records the
// upload's figures in the result.
class SceneUpload {
public:
    SceneUpload(const fusion::Scene& scene, std::size_t gpuBudgetBytes, ProgressiveLoad* arriving, RenderResult& result,
                std::chrono::steady_clock::time_point started)
        : scene_(scene), arriving_(arriving), result_(result), started_(started), gpu_(gpuBudgetBytes) {
        if (arriving_) releaseHostFramesOnceUploaded();
    }

    render::GpuScene& gpu() { return gpu_; }
    bool progressive() const { return arriving_ != nullptr; }
    double secondsSinceStart() const { return secondsSince(started_); }

    // What is there now (all of it, or a progressive load's first frames).
    void uploadPresent(ConsoleProgress& progress) {
        gpu_.sync(scene_, [&](std::size_t done, std::size_t total) { progress(double(done) / total, "uploading to the GPU"); });
        render::checkUploadSucceeded(scene_);
        render::waitForGpu();
        progress.finish();
        result_.uploadSeconds = secondsSinceStart();
    }

    // A progressive load: waits until the frames this picture interpolates are in (exports are
    // exact, never a substitute), then uploads what arrived.
    void waitForFrames(const fusion::SceneFrame& frame) {
        if (arriving_ && !arriving_->complete()) {
            std::size_t needed = 0;
            for (const auto& v : frame.volumes) needed = std::max({needed, v.frames.a, v.frames.b});
            arriving_->waitForFrame(needed);
        }
        uploadArrived();
    }

    // What is still arriving joins (before the movie, which plays every phase, and before the
    // figures are reported).
    void joinRemaining(ConsoleProgress& progress) {
        if (!arriving_ || gpu_.volumesComplete(scene_)) return;
        progress(double(arriving_->joined()) / arriving_->total(), "reading and uploading frames");
        while (!arriving_->complete()) {
            arriving_->waitForFrame(arriving_->joined());
            uploadArrived();
            progress(double(arriving_->joined()) / arriving_->total(), "reading and uploading frames");
        }
        uploadArrived();
        progress.finish();
    }

private:
    // A sequence over the GPU budget streams from its host frames, which all stay; phase 0 is
    // drawn once frame 0 is in either way (each phase waits for its own frames).
    void releaseHostFramesOnceUploaded() {
        if (!gpu_.fitsResident(referenceSequence(scene_))) return;
        // Once a frame's texture is made nothing here reads its host copy, frame 0's included,
        // but for the slice views' automatic window and the bounds they fit: taken now, while
        // it is there.
        for (const auto& v : scene_.volumes)
            if (v.sequence && v.sequence->frames.at(0)) {
                fusion::automaticWindow(v.sequence);
                fusion::signalBounds(v.sequence);
            }
        ProgressiveLoad* arriving = arriving_;
        gpu_.onFrameUploaded([arriving](const fusion::VolumeSequence&, std::size_t k) { arriving->releaseHostFrame(k); });
    }

    void uploadArrived() {
        if (!arriving_ || gpu_.volumesComplete(scene_)) return;
        arriving_->deliver();
        gpu_.sync(scene_);
        if (gpu_.volumesComplete(scene_)) {
            render::waitForGpu();
            result_.allResidentSeconds = secondsSinceStart();
        }
    }

    const fusion::Scene& scene_;
    ProgressiveLoad* arriving_;
    RenderResult& result_;
    std::chrono::steady_clock::time_point started_;
    render::GpuScene gpu_;
};

// A file found bad after its first frames (a progressive read): the pictures this run made go
// again, so that a failed command leaves none of its own behind.
struct RemoveOnFailure {
    std::vector<fs::path>* written;
    bool armed;
    ~RemoveOnFailure() {
        if (!armed || std::uncaught_exceptions() == 0) return;
        std::error_code ec;
        for (const fs::path& p : *written) fs::remove(p, ec);
    }
};

// Every planned phase's pictures, each phase drawn once its frames are on the GPU.
void renderPhases(fusion::Scene& scene, std::vector<fusion::Scene>& single, const PicturePlan& plan, const RenderRequest& request,
                  SceneUpload& upload, render::LayoutRenderer& renderer, ConsoleProgress& progress, RenderResult& result) {
    annotations::AnnotatedView view(request.annotations);
    const fusion::VolumeSequence& reference = referenceSequence(scene);
    for (std::size_t i = 0; i < plan.phases.size(); ++i) {
        if (request.jitterSeed) scene.render.jitterSeed = mixSeed(*request.jitterSeed, std::uint32_t(plan.phases[i]));
        const double phi = reference.framePhases[plan.phases[i]];
        const fusion::SceneFrame frame = fusion::frameAt(scene, phi);
        upload.waitForFrames(frame);
        if (i == 0) {
            render::waitForGpu();
            result.firstFrameResidentSeconds = upload.secondsSinceStart();
        }
        upload.gpu().prefetch(scene, frame, 1);  // a streamed sequence's frame is waited for: exports are exact
        upload.gpu().finishStreaming();
        for (std::size_t v = 0; v < plan.targets.size(); ++v) {
            fusion::Scene& shown = single.empty() ? scene : single[v];
            shown.render.jitterSeed = scene.render.jitterSeed;
            io::writePng(view.render(renderer, shown, frame, upload.gpu(), request.size), plan.targets[v][i], request.overwrite);
            result.written.push_back(plan.targets[v][i]);
        }
        if (i == 0) result.firstPictureSeconds = upload.secondsSinceStart();
        progress(double(i + 1) / plan.phases.size(), "rendering phases");
    }
    progress.finish();
}

void writeMovie(MovieExport& movie, render::LayoutRenderer& renderer, render::GpuScene& gpu, ConsoleProgress& progress,
                RenderResult& result) {
    while (movie.step(renderer, gpu)) progress(movie.progress(), "rendering the movie");
    progress.finish();
    result.written.push_back(movie.finish());
    result.moviePngSequence = movie.isPngSequence();
    result.movieFrames = movie.frameCount();
    result.movieFps = movie.fps();
}
}  // namespace

RenderResult renderScene(const fusion::Scene& sceneIn, const RenderRequest& request, const std::filesystem::path& outDir,
                         ConsoleProgress& progress, ProgressiveLoad* arriving) {
    checkDrawable(request);
    fusion::Scene scene = requestedScene(sceneIn, request);
    std::vector<fusion::Scene> single = singleViewScenes(scene, request);
    // Everything that can be refused is refused before the upload.
    const PicturePlan plan = planPictures(scene, request, outDir);
    const std::unique_ptr<MovieExport> movie = openMovie(scene, request);
    log::debug("render: {} phase(s), {} picture(s) of {}x{} each{}", plan.phases.size(), plan.targets.size(), request.size.x,
               request.size.y, movie ? ", and a movie" : "");

    RenderResult result;
    render::requireGl45();
    const auto uploadStarted = std::chrono::steady_clock::now();
    render::checkSceneFitsGpu(scene);  // exit 4 with the sizes, before a texture is made
    SceneUpload upload(scene, request.gpuBudgetBytes, arriving, result, uploadStarted);
    upload.uploadPresent(progress);
    log::debug("render: {} frame(s) uploaded, {:.1f} MiB of textures, in {:.3f} s", upload.gpu().uploadCount(),
               upload.gpu().gpuBytes() / 1048576.0, result.uploadSeconds);

    const auto renderStarted = std::chrono::steady_clock::now();
    render::LayoutRenderer renderer;
    RemoveOnFailure removeOnFailure{&result.written, arriving != nullptr && request.overwrite == io::Overwrite::No};
    renderPhases(scene, single, plan, request, upload, renderer, progress, result);
    upload.joinRemaining(progress);
    render::waitForGpu();
    result.uploadedFrames = upload.gpu().uploadCount();
    result.gpuMiB = upload.gpu().gpuBytes() / 1048576.0;
    if (movie) writeMovie(*movie, renderer, upload.gpu(), progress, result);
    result.renderSeconds = secondsSince(renderStarted);
    return result;
}

}  // namespace phasecast::app
