// What each scripted command does (the list and its syntax are in Script.cpp).
#include "viewer/LiveStreams.h"
#include "viewer/Modality.h"
#include "viewer/Script.h"
#include "viewer/Adjustment.h"

#include "fusion/Clipping.h"
#include "fusion/DefaultScene.h"
#include "viewer/ViewerState.h"
#include "viewer/ViewerStats.h"

#include "Options.h"
#include "SceneLoading.h"
#include "io/video/PngWriter.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace phasecast::app {

namespace {
double number(const ScriptCommand& c, std::size_t i) {
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(c.args.at(i), &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != c.args[i].size() || !std::isfinite(v))
        throw UsageError("--script: '" + c.text + "': expected a number, got '" + c.args[i] + "'");
    return v;
}

bool onOff(const ScriptCommand& c, std::size_t i) {
    const std::string& a = c.args.at(i);
    if (a == "on" || a == "1" || a == "true") return true;
    if (a == "off" || a == "0" || a == "false") return false;
    throw UsageError("--script: '" + c.text + "': expected on or off, got '" + a + "'");
}

std::size_t modality(const ViewerState& s, const ScriptCommand& c, std::size_t i = 0) {
    const auto m = findModality(s.scene, c.args.at(i));
    if (!m) throw UsageError("--script: '" + c.text + "': no modality '" + c.args[i] + "' (0-" +
                             std::to_string(modalityCount(s.scene) - 1) + " or a name)");
    return *m;
}

io::Overwrite overwriteFlag(const ScriptCommand& c, std::size_t i) {
    if (c.args.size() <= i) return io::Overwrite::No;
    if (c.args[i] != "overwrite") throw UsageError("--script: '" + c.text + "': expected 'overwrite', got '" + c.args[i] + "'");
    return io::Overwrite::Yes;
}
// A letter, a digit, tab or space as its GLFW key code.
int keyCode(const ScriptCommand& c) {
    const std::string& k = c.args[0];
    if (k == "tab") return GLFW_KEY_TAB;
    if (k == "space") return GLFW_KEY_SPACE;
    if (k.size() == 1 && std::isalpha(static_cast<unsigned char>(k[0]))) return GLFW_KEY_A + (std::tolower(static_cast<unsigned char>(k[0])) - 'a');
    if (k.size() == 1 && std::isdigit(static_cast<unsigned char>(k[0]))) return GLFW_KEY_0 + (k[0] - '0');
    throw UsageError("--script: '" + c.text + "': expected a letter, a digit, tab or space");
}
}  // namespace

double scriptNumber(const ScriptCommand& c, std::size_t i) { return number(c, i); }

// A pending `live-wait`: true while the first stream has fewer images than asked for, or its
// newest has not been shown yet. Past the deadline it fails (the run ends with exit 1).
bool ScriptRunner::liveWaiting(ViewerState& s) {
    if (liveImages_ == 0) return false;
    const LiveStream& l = s.live->streams.front();
    const bool arrived = l.receiver && l.receiver->status().images >= liveImages_;
    if (arrived && liveShownAtArrival_ < 0) liveShownAtArrival_ = long(l.framesShown);
    // The newest shown (the stream ended or paused), or one taken after the Nth came (a stream
    // faster than the display, whose newest is never the last).
    if (arrived && ((l.images->size() == 0 && l.uploading.empty() && l.shown) || long(l.framesShown) > liveShownAtArrival_)) {
        liveImages_ = 0;
        return false;
    }
    if (io::liveClockSeconds() > liveDeadline_) {
        const std::string what = std::to_string(liveImages_) + " images did not come in time: " + describeLiveStream(s, l);
        liveImages_ = 0;
        throw std::runtime_error("--script: live-wait: " + what);
    }
    return true;
}

void ScriptRunner::step(ViewerState& s) {
    if (s.movie || s.loader) return;  // a `movie` or `open` runs to its end first
    if (wait_ > 0) {
        --wait_;
        return;
    }
    if (liveWaiting(s)) return;
    if (next_ >= commands_.size()) return;
    const ScriptCommand& c = commands_[next_++];
    // Frames of a progressive open still arriving: `stats` and `wait` run beside them (a test
    // sees the first pictures drawn while they come); every other command waits for them all.
    if (c.name != "stats" && c.name != "wait") s.finishArrivingFrames();
    if (runAdjustmentCommand(s, c)) return;  // drag, fan, scale, rpeak, beat (AdjustmentScript.cpp)
    const std::string& n = c.name;
    fusion::Scene& scene = s.scene;
    if (runMeasurementCommand(s, c)) return;  // ScriptMeasurements.cpp (undo, redo: with the tool on)
    if (runLandmarkCommand(s, c)) return;  // ScriptLandmarks.cpp
    if (n == "play") s.clock.play();
    else if (n == "pause") s.clock.pause();
    else if (n == "toggle") s.clock.toggle();
    else if (n == "phase") {
        const double phi = number(c, 0);
        if (!(phi >= 0.0 && phi < 1.0)) throw UsageError("--script: '" + c.text + "': expected a phase in [0,1)");
        scrubPhase(s, phi);
    } else if (n == "frame") {
        const auto& phases = scene.referenceSequence()->framePhases;
        const double k = number(c, 0);
        if (!(k >= 0 && k < double(phases.size()) && k == std::floor(k)))
            throw UsageError("--script: '" + c.text + "': no such frame (0-" + std::to_string(phases.size() - 1) + ")");
        scrubPhase(s, phases[std::size_t(k)]);
    } else if (n == "step") {
        const int k = int(number(c, 0));
        for (int i = 0; i < std::abs(k); ++i) stepPhase(s, k > 0 ? +1 : -1);
    } else if (n == "bpm") {
        const double bpm = number(c, 0);
        if (!(bpm > 0 && bpm <= 400)) throw UsageError("--script: '" + c.text + "': expected a heart rate in (0, 400]");
        s.clock.setHeartRate(bpm);
    } else if (n == "speed") s.clock.setSpeed(number(c, 0));
    else if (n == "loop") s.clock.setLoop(onOff(c, 0));
    else if (n == "opacity") {
        const double v = number(c, 1);
        if (!(v >= 0 && v <= 1)) throw UsageError("--script: '" + c.text + "': expected an opacity in [0,1]");
        *fieldsOf(scene, modality(s, c)).opacity = v;
    } else if (n == "visible") *fieldsOf(scene, modality(s, c)).visible = onOff(c, 1);
    else if (n == "select") s.selected = modality(s, c);
    else if (n == "interpolate") *fieldsOf(scene, modality(s, c)).interpolateTime = onOff(c, 1);
    else if (n == "preset") {
        const ModalityRef m = modalityAt(scene, modality(s, c));
        if (m.plane) throw UsageError("--script: '" + c.text + "': presets are for volumes");
        fusion::VolumeLayer& v = scene.volumes[m.index];
        try {
            v.transferFunction = fusion::presetForData(c.args[1], *v.sequence);
        } catch (const std::invalid_argument& e) {
            throw UsageError("--script: '" + c.text + "': " + e.what());
        }
    } else if (n == "window" || n == "colormap") {
        const ModalityRef m = modalityAt(scene, modality(s, c));
        if (!m.plane) throw UsageError("--script: '" + c.text + "': window/level and colour maps are for planes");
        fusion::PlaneLayer& p = scene.planes[m.index];
        if (n == "window") {
            p.window = number(c, 1);
            p.level = number(c, 2);
        } else if (const auto map = fusion::parseColourMap(c.args[1])) {
            p.colorMap = *map;
        } else {
            throw UsageError("--script: '" + c.text + "': expected gray, hot or cool");
        }
    } else if (n == "shading") {
        const ModalityRef m = modalityAt(scene, modality(s, c));
        if (m.plane) throw UsageError("--script: '" + c.text + "': shading is for volumes");
        scene.volumes[m.index].shading.enabled = onOff(c, 1);
    } else if (n == "mode") {
        if (c.args[0] == "composite") scene.render.mode = fusion::RenderMode::Composite;
        else if (c.args[0] == "mip") scene.render.mode = fusion::RenderMode::MaximumIntensity;
        else if (c.args[0] == "minip") scene.render.mode = fusion::RenderMode::MinimumIntensity;
        else throw UsageError("--script: '" + c.text + "': expected composite, mip or minip");
    } else if (n == "cut") {
        const ModalityRef m = modalityAt(scene, modality(s, c));
        fusion::LayerClipping& clip = m.plane ? scene.planes[m.index].clipping : scene.volumes[m.index].clipping;
        if (c.args[1] == "off") {
            clip.planes.clear();
        } else {
            const ModalityRef p = modalityAt(scene, modality(s, c, 1));
            if (!p.plane) throw UsageError("--script: '" + c.text + "': '" + c.args[1] + "' is not an ultrasound plane");
            clip.planes = {fusion::clipAlongPlane(scene, p.index, s.clock.phase(), scene.camera.eye)};
        }
    } else if (n == "view") {
        bool found = false;
        for (int v = 0; v < 6; ++v)
            if (c.args[0] == fusion::anatomicalViewName(fusion::AnatomicalView(v))) {
                applyStandardView(s, fusion::AnatomicalView(v));
                found = true;
            }
        if (!found) throw UsageError("--script: '" + c.text + "': expected anterior, posterior, left, right, superior or inferior");
    } else if (n == "orbit") scene.camera.orbit(number(c, 0), number(c, 1));
    else if (n == "zoom") scene.camera.zoom(number(c, 0));
    else if (n == "reset") scene.camera = s.home;
    else if (n == "clip" || n == "crop") {
        if (c.args.size() == 1 && c.args[0] == "off") {
            if (n == "clip") scene.clipPlanes.clear();
            else scene.cropBox.enabled = false;
        } else if (c.args.size() == 6) {
            const dvec3 a(number(c, 0), number(c, 1), number(c, 2)), b(number(c, 3), number(c, 4), number(c, 5));
            if (n == "clip") {
                if (glm::length(b) == 0.0) throw UsageError("--script: '" + c.text + "': the normal must not be zero");
                scene.clipPlanes = {{a, b, true}};
            } else {
                scene.cropBox = {glm::min(a, b), glm::max(a, b), true};
            }
        } else {
            throw UsageError("--script: '" + c.text + "': expected 'off' or six numbers");
        }
    } else if (n == "nudge") {
        bool all = true;
        if (c.args.size() == 8) {
            if (c.args[7] != "all" && c.args[7] != "phase") throw UsageError("--script: '" + c.text + "': expected all or phase");
            all = c.args[7] == "all";
        }
        nudgeRegistration(s, modality(s, c), {number(c, 1), number(c, 2), number(c, 3)}, {number(c, 4), number(c, 5), number(c, 6)}, all);
    } else if (n == "register") {
        if (c.args.size() > 1 && c.args[1] != "nmi" && c.args[1] != "lc2") throw UsageError("--script: '" + c.text + "': expected nmi or lc2");
        registerModality(s, modality(s, c), c.args.size() > 1 && c.args[1] == "lc2" ? fusion::RegistrationMetric::Lc2
                                                                                     : fusion::RegistrationMetric::Nmi);
    } else if (n == "add") {
        addModality(s, c.args[0]);
    } else if (n == "itk") saveRegistrationItk(s, modality(s, c), c.args[1], overwriteFlag(c, 2));
    else if (n == "save") saveSession(s, c.args[0], overwriteFlag(c, 1));
    else if (n == "open") {
        const std::filesystem::path file = c.args[0];
        s.loader = SceneLoader::open(file);
    } else if (n == "screenshot") {
        ivec2 size{0, 0};
        std::size_t next = 1;
        if (c.args.size() > 1 && c.args[1] != "overwrite") {
            size = parseSize(c.args[1]);
            next = 2;
        }
        saveScreenshot(s, c.args[0], size, overwriteFlag(c, next));
    } else if (n == "movie") {
        MovieRequest r;
        r.file = c.args[0];
        std::size_t i = 1;
        if (c.args.size() > i && c.args[i] != "overwrite") r.cycles = number(c, i++);
        if (c.args.size() > i && c.args[i] != "overwrite") r.fps = number(c, i++);
        r.size = s.framebufferSize();
        if (c.args.size() > i && c.args[i] != "overwrite") r.size = parseSize(c.args[i++]);
        r.overwrite = overwriteFlag(c, i);
        startMovie(s, r);
    } else if (n == "capture") {
        io::writePng(s.renderView(s.framebufferSize()), c.args[0], overwriteFlag(c, 1));
        s.report("capture: " + c.args[0]);
    } else if (n == "grab") {
        s.pendingGrab = c.args[0];
        s.pendingGrabOverwrite = overwriteFlag(c, 1);
    } else if (n == "panel") {
        static const char* names[] = {"modalities", "playback", "camera", "views", "registration", "calibration", "measurements", "export", "help"};
        if (std::find(std::begin(names), std::end(names), c.args[0]) == std::end(names))
            throw UsageError("--script: '" + c.text + "': expected modalities, playback, camera, views, registration, calibration, measurements, export or help");
        if (c.args[0] == "help") s.showHelp = s.scrollToHelp = true;
        else s.openPanel = c.args[0];
    } else if (n == "layout") {
        const auto layout = fusion::parseLayout(c.args[0]);
        if (!layout) throw UsageError("--script: '" + c.text + "': expected 1, 1x2, 2x2, 1+3, plane or cardiac");
        setLayout(s, *layout);
    } else if (n == "views") {
        try {
            scene.workspace.views.clear();
            for (const fusion::ViewSpec& v : fusion::parseViewList(c.args[0])) {
                fusion::ViewState state;
                state.spec = v;
                scene.workspace.views.push_back(state);
            }
        } catch (const std::invalid_argument& e) {
            throw UsageError("--script: '" + c.text + "': " + e.what());
        }
    } else if (n == "cursor") {
        scene.workspace.cursor = fusion::WorldCursor{{number(c, 0), number(c, 1), number(c, 2)}};
    } else if (n == "click") {
        const dvec2 pixel{number(c, 0), number(c, 1)};
        placeViewsAsCaptured(s);
        if (s.measuring.active) {  // a click of the measuring tool, as the mouse's
            if (!measuringClick(s, pixel)) throw UsageError("--script: '" + c.text + "': " + s.status.text);
        } else if (!clickSliceView(s, pixel) && !clickThreeDView(s, pixel))
            throw UsageError("--script: '" + c.text + "': neither a slice view nor the volume in a 3D view at that pixel");
    } else if (n == "scroll") {
        placeViewsAsCaptured(s);
        if (!scrollSliceView(s, {number(c, 0), number(c, 1)}, int(number(c, 2))))
            throw UsageError("--script: '" + c.text + "': no slice view at that pixel");
    } else if (n == "overlay") {
        const std::size_t m = modality(s, c);
        const ModalityRef ref = modalityAt(scene, m);
        fusion::LayerSliceStyle& style =
            ref.plane ? fusion::editPlaneStyle(scene.workspace, ref.index) : fusion::editVolumeStyle(scene.workspace, ref.index);
        const auto mode = fusion::parseOverlayMode(c.args[1]);
        if (!mode) throw UsageError("--script: '" + c.text + "': expected blend, checkerboard, fusion, edges, swipe or flicker");
        style.mode = *mode;
        if (c.args.size() > 2) {
            const double x = number(c, 2);
            if (*mode == fusion::OverlayMode::Checkerboard) style.checkerMm = std::max(x, 0.1);
            else if (*mode == fusion::OverlayMode::Swipe) style.swipe = std::clamp(x, 0.0, 1.0);
            else if (*mode == fusion::OverlayMode::Flicker) style.flickerHz = std::max(x, 0.01);
            else style.opacity = std::clamp(x, 0.0, 1.0);
        }
    } else if (n == "annotations") {
        s.view->setAnnotations(onOff(c, 0));
    } else if (n == "mark") {
        if (c.args[0] == "ed") markCardiacEvent(s, fusion::CardiacEvent::EndDiastole);
        else if (c.args[0] == "es") markCardiacEvent(s, fusion::CardiacEvent::EndSystole);
        else if (c.args[0] == "clear") clearCardiacEvents(s);
        else throw UsageError("--script: '" + c.text + "': expected ed, es or clear");
    } else if (n == "key") {
        pressKey(s, keyCode(c), 0);
    } else if (n == "stats") {
        std::printf("%s\n", viewerStatsLine(s).c_str());
        std::fflush(stdout);
    } else if (n == "live") {
        if (!s.live) throw UsageError("--script: 'live': the scene has no live (igtl://) modality");
        for (const LiveStream& l : s.live->streams)
            std::printf("live: plane %zu %s: %s\n", l.plane, s.scene.planes[l.plane].source.c_str(), describeLiveStream(s, l).c_str());
        std::fflush(stdout);
    } else if (n == "live-wait") {
        if (!s.live) throw UsageError("--script: 'live-wait': the scene has no live (igtl://) modality");
        liveImages_ = std::uint64_t(std::max(1.0, number(c, 0)));
        liveShownAtArrival_ = -1;
        liveDeadline_ = io::liveClockSeconds() + (c.args.size() > 1 ? number(c, 1) : 30.0);
    } else if (n == "live-connect") {
        const std::size_t i = c.args.size() > 1 ? std::size_t(std::max(0.0, number(c, 1))) : 0;
        if (!s.live || i >= s.live->streams.size()) throw UsageError("--script: '" + c.text + "': no such live stream");
        setLiveConnected(s, i, onOff(c, 0));
    } else if (n == "wait") wait_ = std::max(0, int(number(c, 0)));
    else if (n == "quit") s.quit = true;
}

}  // namespace phasecast::app
