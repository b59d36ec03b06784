// The viewer's actions, shared by keys, panels and the script.
#include "viewer/LiveStreams.h"
#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

#include "fusion/PoseDrag.h"

#include "fusion/CardiacEvents.h"
#include "ExitCode.h"
#include "io/InputError.h"
#include "io/output/InputRegistry.h"
#include "io/scene/ItkTransformFile.h"
#include "io/video/PngWriter.h"
#include "io/scene/SceneFile.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace phasecast::app {

namespace fs = std::filesystem;

ivec2 ViewerState::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    return {std::max(w, 1), std::max(h, 1)};
}

int ViewerState::sidePanelWidth(ivec2 fb) const {
    // 420 px holds every panel's labels at the default size; small windows keep 40 % for it.
    return showUi ? std::min(420, int(0.4 * fb.x)) : 0;
}

render::ViewRect ViewerState::dockedViewRect(ivec2 fb) const {
    const int left = sidePanelWidth(fb);
    const int bottom = showUi ? std::min(int(std::ceil(statusHeight)), fb.y / 3) : 0;
    return {{left, bottom}, {std::max(1, fb.x - left), std::max(1, fb.y - bottom)}};
}

namespace {
// A picture of a frame the file did not give would be a stand-in labelled as real: refused (exit 3
// for a script, as `render` of the same file fails).
void refuseMissingFrames(const ViewerState& s, double phase) {
    const std::vector<fusion::MissingFrame> missing = fusion::missingFramesAt(s.scene, phase);
    if (missing.empty()) return;
    const fusion::VolumeLayer& layer = s.scene.volumes[missing[0].layer];
    throw io::InputError(s.scenePath, "frame " + std::to_string(missing[0].frame + 1) + " of " + std::to_string(layer.sequence->frameCount()),
                         "is not in the file (" + layer.sequence->missingReason + "): no picture of it is drawn");
}
}  // namespace

fusion::RgbaImage ViewerState::renderView(ivec2 size) {
    refuseMissingFrames(*this, clock.phase());
    showLandmarks(*this);  // the markers draw the pairs as edited now
    showMeasuring(*this);
    // A streamed sequence's frame of this phase is waited for, as `render` does: a capture or a
    // screenshot is exact, never the nearest resident frame standing in.
    const fusion::SceneFrame frame = currentFrame();
    gpu->prefetch(scene, frame, 1);
    gpu->finishStreaming();
    return view->render(*caster, scene, frame, *gpu, size);
}

void ViewerState::report(std::string text, bool error) {
    std::fprintf(error ? stderr : stdout, "%s%s\n", error ? "phasecast: " : "", text.c_str());
    std::fflush(error ? stderr : stdout);
    status = {std::move(text), error};
}

void ViewerState::deliverArrivingFrames() {
    if (!arriving) return;
    try {
        arriving->deliver();
    } catch (const std::exception& e) {
        // The frames read stay; the others are marked missing (ProgressiveLoad::deliver), shown
        // as such on the timeline and in the picture, and refused by captures.
        const std::size_t joined = arriving->joined(), total = arriving->total();
        report(std::string("reading the other frames failed: ") + e.what() + "; frames " + std::to_string(joined + 1) + "-" +
                   std::to_string(total) + " of " + std::to_string(total) + " are missing (marked on the timeline, never drawn)",
               true);
        arriving.reset();
        return;
    }
    if (arriving->complete()) {
        report("all " + std::to_string(arriving->total()) + " frames read");
        arriving.reset();
    }
}

void ViewerState::finishArrivingFrames() {
    if (!arriving) return;
    try {
        arriving->waitForAll();
    } catch (const std::exception&) {
        // A read that ended early: deliverArrivingFrames() reports it and keeps the frames read.
    }
    deliverArrivingFrames();
    gpu->sync(scene);
}

void guarded(ViewerState& s, const std::function<void()>& action) {
    try {
        action();
    } catch (const std::exception& e) {
        s.report(e.what(), true);
    }
}

void adoptScene(ViewerState& s, fusion::Scene scene, fs::path path) {
    s.scene = std::move(scene);
    s.scenePath = std::move(path);
    s.measuring = MeasuringTool{};  // its undo steps were of the scene before
    s.home = s.scene.camera;
    const fusion::Playback& p = s.scene.playback;
    s.clock = fusion::PhaseClock(p.bpm);
    if (!p.rPeaks.empty()) s.clock.setRPeaks(p.rPeaks);
    s.clock.setSpeed(p.speed);
    s.clock.setLoop(p.loop);
    s.clock.scrub(p.phase);
    if (p.playing) s.clock.play();
    s.selected = std::min<std::size_t>(s.selected, modalityCount(s.scene) - 1);
    s.landmarks = {};
    s.landmarks.modality = modalityCount(s.scene) > 1 ? 1 : 0;
    loadLandmarks(s.landmarks, s.scene);
    s.histograms.clear();
    s.sceneReady = true;
    try {
        startLiveStreams(s);  // the scene's igtl:// planes connect now
    } catch (const std::exception& e) {
        s.report(e.what(), true);
        if (!s.options.capture.empty() || !s.options.script.empty()) s.exitCode = toInt(failureOf(e).code), s.quit = true;
    }
}

void stepPhase(ViewerState& s, int direction) {
    s.clock.pause();
    if (const fusion::VolumeSequence* reference = s.scene.referenceSequence()) s.clock.stepFrames(direction, reference->framePhases);
}

void markCardiacEvent(ViewerState& s, fusion::CardiacEvent event) {
    const fusion::VolumeSequence* reference = s.scene.referenceSequence();
    if (!reference || event == fusion::CardiacEvent::None) return;
    // The phase of the reference frame shown now: the tag then marks exactly that frame.
    const double phase = reference->framePhases[fusion::nearestFrame(reference->framePhases, s.clock.phase())];
    (event == fusion::CardiacEvent::EndDiastole ? s.scene.playback.endDiastolePhase : s.scene.playback.endSystolePhase) = phase;
    char text[96];
    std::snprintf(text, sizeof text, "%s set at phase %.3f", fusion::cardiacEventTag(event), phase);
    s.report(text);
}

void clearCardiacEvents(ViewerState& s) {
    s.scene.playback.endDiastolePhase.reset();
    s.scene.playback.endSystolePhase.reset();
    s.report("ED/ES: back to the data's");
}

void scrubPhase(ViewerState& s, double phase) {
    s.clock.pause();
    s.clock.scrub(phase);
}

void applyStandardView(ViewerState& s, fusion::AnatomicalView view) {
    const auto [lo, hi] = s.scene.worldBounds(fusion::Scene::BoundsOf::Signal);  // as the default camera is fitted
    s.scene.camera = fusion::Camera::standardView(view, lo, hi, s.scene.camera.fovYDegrees);
}

void setPlaybackFromClock(ViewerState& s) {
    fusion::Playback& p = s.scene.playback;
    p.bpm = s.clock.heartRate();
    p.speed = s.clock.speed();
    p.loop = s.clock.loop();
    p.playing = s.clock.playing();
    p.phase = s.clock.phase();
}

void saveSession(ViewerState& s, const fs::path& file, io::Overwrite overwrite) {
    setPlaybackFromClock(s);
    storeLandmarks(s.landmarks, s.scene);
    // Saving over the scene the viewer opened is its Save (still only with overwrite).
    if (!s.scenePath.empty() && fs::weakly_canonical(s.scenePath) == fs::weakly_canonical(file)) io::forgetInput(file);
    io::writeScene(s.scene, file, overwrite);
    s.scenePath = file;
    s.report("saved the session to " + file.string());
}

void saveScreenshot(ViewerState& s, const fs::path& file, ivec2 size, io::Overwrite overwrite) {
    // The view as it is on screen (its docked rectangle), before the first frame the window.
    if (size.x <= 0 || size.y <= 0) size = s.viewRect.size.x > 0 ? s.viewRect.size : s.framebufferSize();
    fs::path sidecar = file;
    sidecar.replace_extension(".json");
    // Both refused before either is written.
    for (const fs::path& p : {file, sidecar}) io::checkOutputTarget(p, overwrite);
    s.finishArrivingFrames();  // the phase shown, never a substitute for a frame still arriving
    // Rendered offscreen at the chosen size by the same ray caster: not a stretched grab.
    const double phase = s.clock.phase();
    const fusion::RgbaImage image = s.renderView(size);
    // The sidecar is a scene file paused at this phase: `phasecast render FILE.json` (or `view`)
    // reproduces the picture.
    fusion::Scene state = s.scene;
    setPlaybackFromClock(s);
    state.playback = s.scene.playback;
    state.playback.playing = false;
    state.playback.phase = phase;
    const std::string json = io::sceneToJsonText(state, sidecar);
    io::writePng(image, file, overwrite);
    io::writeOutputFile(sidecar, overwrite, json);
    char text[64];
    std::snprintf(text, sizeof text, " (%dx%d, phase %.3f)", size.x, size.y, phase);
    s.report("screenshot: " + file.string() + text + " + " + sidecar.filename().string());
}

void startMovie(ViewerState& s, const MovieRequest& request) {
    s.finishArrivingFrames();  // every phase the movie plays is exact
    for (const fusion::VolumeLayer& v : s.scene.volumes)
        if (v.visible && v.sequence && !v.sequence->missingFrames.empty())
            throw io::InputError(s.scenePath, v.name, std::to_string(v.sequence->missingFrames.size()) + " of its " +
                                                          std::to_string(v.sequence->frameCount()) +
                                                          " frames are not in the file: a movie of it would stop the heart");
    setPlaybackFromClock(s);
    MovieRequest r = request;
    r.annotations = s.view->annotations();  // what the view shows is what the movie gets
    s.movie = std::make_unique<MovieExport>(s.scene, r);
    char how[96];
    std::snprintf(how, sizeof how, " (%dx%d at %g fps%s)", r.size.x, r.size.y, s.movie->fps(),
                  s.movie->perAcquiredPhase() ? ", one frame per acquired phase" : "");
    s.report("exporting " + std::to_string(s.movie->frameCount()) + " frames to " + request.file.string() + how);
}

ivec2 movieSizeOfView(const ViewerState& s) {
    const ivec2 view = s.viewRect.size.x > 0 ? s.viewRect.size : s.framebufferSize();
    return glm::max(view / 2 * 2, ivec2(2));
}

void nudgeRegistration(ViewerState& s, std::size_t m, const dvec3& translationMm, const dvec3& rotationDegrees,
                       bool allPhases) {
    ModalityFields f = fieldsOf(s.scene, m);
    fusion::Registration& reg = *f.registration;
    const double phase = s.clock.phase();
    // The centre of rotation: the centre of the modality's current frame where it is shown now.
    const ModalityRef ref = modalityAt(s.scene, m);
    const fusion::SceneFrame frame = fusion::frameAt(s.scene, phase);
    if (!f.sequence) throw io::InputError(s.scenePath, *f.name, "no frame has arrived yet: nothing to move");
    const auto [lo, hi] = f.sequence->geometry.worldBounds();
    dvec3 centre = transformPoint(reg.at(phase), 0.5 * (lo + hi));
    for (const auto& v : frame.volumes)
        if (!ref.plane && v.layer == ref.index) centre = transformPoint(glm::inverse(v.textureFromWorld), dvec3(0.5));
    for (const auto& p : frame.planes)
        if (ref.plane && p.layer == ref.index) centre = transformPoint(p.worldFromTexture, dvec3(0.5));
    dmat4 rotation(1.0);
    rotation = glm::rotate(rotation, glm::radians(rotationDegrees.z), dvec3(0, 0, 1));
    rotation = glm::rotate(rotation, glm::radians(rotationDegrees.y), dvec3(0, 1, 0));
    rotation = glm::rotate(rotation, glm::radians(rotationDegrees.x), dvec3(1, 0, 0));
    const dmat4 delta = glm::translate(dmat4(1.0), centre + translationMm) * rotation * glm::translate(dmat4(1.0), -centre);

    // One phase: the key of the reference frame nearest the current phase (fusion/PoseDrag).
    reg = fusion::movedRegistration(reg, delta, allPhases ? std::nullopt : std::optional<double>(phase),
                                    s.scene.referenceSequence()->framePhases);
}

void saveRegistrationItk(ViewerState& s, std::size_t m, const fs::path& file, io::Overwrite overwrite) {
    const fusion::Registration& reg = *fieldsOf(s.scene, m).registration;
    // ITK maps fixed (reference) points to moving (modality) points: the inverse of ours.
    io::writeItkTransform(glm::inverse(reg.at(s.clock.phase())), file, overwrite);
    s.report("saved the registration of " + *fieldsOf(s.scene, m).name + " to " + file.string());
}

void moveClipPlane(ViewerState& s, double mm) {
    if (s.scene.clipPlanes.empty()) {
        const auto [lo, hi] = s.scene.worldBounds();
        const fusion::RayBasis b = s.scene.camera.rayBasis(1.0);
        s.scene.clipPlanes.push_back({0.5 * (lo + hi), b.forward, true});
    }
    fusion::ClipPlane& c = s.scene.clipPlanes[0];
    c.enabled = true;
    c.point += mm * glm::normalize(c.normal);
}

}  // namespace phasecast::app
