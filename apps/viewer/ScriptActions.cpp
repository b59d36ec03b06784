// What each scripted command does, and the one command table (name, word counts, help, handler)
// that the parser, the help panel and the keys read.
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

void ScriptRunner::waitForLive(std::uint64_t images, double seconds) {
    liveImages_ = images;
    liveShownAtArrival_ = -1;
    liveDeadline_ = io::liveClockSeconds() + seconds;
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
    const ScriptCommandEntry* entry = findScriptCommand(c.name);  // parseScript refused the unknown
    // Frames of a progressive open still arriving: `stats` and `wait` run beside them (a test
    // sees the first pictures drawn while they come); every other command waits for them all.
    if (!entry || !entry->whileArriving) s.finishArrivingFrames();
    if (entry) entry->run(s, c, this);
}

void runCommand(ViewerState& s, const ScriptCommand& c) {
    if (const ScriptCommandEntry* entry = findScriptCommand(c.name)) entry->run(s, c, nullptr);
}

namespace {
// The handlers, one a command; `runner` is null when a key runs one.
using Runner = ScriptRunner*;

void phase(ViewerState& s, const ScriptCommand& c, Runner) {
    const double phi = number(c, 0);
    if (!(phi >= 0.0 && phi < 1.0)) throw UsageError("--script: '" + c.text + "': expected a phase in [0,1)");
    scrubPhase(s, phi);
}

void frame(ViewerState& s, const ScriptCommand& c, Runner) {
    const auto& phases = s.scene.referenceSequence()->framePhases;
    const double k = number(c, 0);
    if (!(k >= 0 && k < double(phases.size()) && k == std::floor(k)))
        throw UsageError("--script: '" + c.text + "': no such frame (0-" + std::to_string(phases.size() - 1) + ")");
    scrubPhase(s, phases[std::size_t(k)]);
}

void step(ViewerState& s, const ScriptCommand& c, Runner) {
    const int k = int(number(c, 0));
    for (int i = 0; i < std::abs(k); ++i) stepPhase(s, k > 0 ? +1 : -1);
}

void bpm(ViewerState& s, const ScriptCommand& c, Runner) {
    const double rate = number(c, 0);
    if (!(rate > 0 && rate <= 400)) throw UsageError("--script: '" + c.text + "': expected a heart rate in (0, 400]");
    s.clock.setHeartRate(rate);
}

void opacity(ViewerState& s, const ScriptCommand& c, Runner) {
    const double v = number(c, 1);
    if (!(v >= 0 && v <= 1)) throw UsageError("--script: '" + c.text + "': expected an opacity in [0,1]");
    *fieldsOf(s.scene, modality(s, c)).opacity = v;
}

void preset(ViewerState& s, const ScriptCommand& c, Runner) {
    const ModalityRef m = modalityAt(s.scene, modality(s, c));
    if (m.plane) throw UsageError("--script: '" + c.text + "': presets are for volumes");
    fusion::VolumeLayer& v = s.scene.volumes[m.index];
    try {
        v.transferFunction = fusion::presetForData(c.args[1], *v.sequence);
    } catch (const std::invalid_argument& e) {
        throw UsageError("--script: '" + c.text + "': " + e.what());
    }
}

fusion::PlaneLayer& planeOf(ViewerState& s, const ScriptCommand& c) {
    const ModalityRef m = modalityAt(s.scene, modality(s, c));
    if (!m.plane) throw UsageError("--script: '" + c.text + "': window/level and colour maps are for planes");
    return s.scene.planes[m.index];
}

void window(ViewerState& s, const ScriptCommand& c, Runner) {
    fusion::PlaneLayer& p = planeOf(s, c);
    p.window = number(c, 1);
    p.level = number(c, 2);
}

void colormap(ViewerState& s, const ScriptCommand& c, Runner) {
    fusion::PlaneLayer& p = planeOf(s, c);
    const auto map = fusion::parseColourMap(c.args[1]);
    if (!map) throw UsageError("--script: '" + c.text + "': expected gray, hot or cool");
    p.colorMap = *map;
}

void shading(ViewerState& s, const ScriptCommand& c, Runner) {
    const ModalityRef m = modalityAt(s.scene, modality(s, c));
    if (m.plane) throw UsageError("--script: '" + c.text + "': shading is for volumes");
    s.scene.volumes[m.index].shading.enabled = onOff(c, 1);
}

void mode(ViewerState& s, const ScriptCommand& c, Runner) {
    fusion::RenderMode& to = s.scene.render.mode;
    if (c.args[0] == "composite") to = fusion::RenderMode::Composite;
    else if (c.args[0] == "mip") to = fusion::RenderMode::MaximumIntensity;
    else if (c.args[0] == "minip") to = fusion::RenderMode::MinimumIntensity;
    else throw UsageError("--script: '" + c.text + "': expected composite, mip or minip");
}

void cut(ViewerState& s, const ScriptCommand& c, Runner) {
    fusion::Scene& scene = s.scene;
    const ModalityRef m = modalityAt(scene, modality(s, c));
    fusion::LayerClipping& clip = m.plane ? scene.planes[m.index].clipping : scene.volumes[m.index].clipping;
    if (c.args[1] == "off") {
        clip.planes.clear();
        return;
    }
    const ModalityRef p = modalityAt(scene, modality(s, c, 1));
    if (!p.plane) throw UsageError("--script: '" + c.text + "': '" + c.args[1] + "' is not an ultrasound plane");
    clip.planes = {fusion::clipAlongPlane(scene, p.index, s.clock.phase(), scene.camera.eye)};
}

void view(ViewerState& s, const ScriptCommand& c, Runner) {
    bool found = false;
    for (int v = 0; v < 6; ++v)
        if (c.args[0] == fusion::anatomicalViewName(fusion::AnatomicalView(v))) {
            applyStandardView(s, fusion::AnatomicalView(v));
            found = true;
        }
    if (!found) throw UsageError("--script: '" + c.text + "': expected anterior, posterior, left, right, superior or inferior");
}

// `clip` (a plane through P keeping the side N points to) or `crop` (a box): off or six numbers.
void clipOrCrop(ViewerState& s, const ScriptCommand& c, bool clip) {
    fusion::Scene& scene = s.scene;
    if (c.args.size() == 1 && c.args[0] == "off") {
        if (clip) scene.clipPlanes.clear();
        else scene.cropBox.enabled = false;
    } else if (c.args.size() == 6) {
        const dvec3 a(number(c, 0), number(c, 1), number(c, 2)), b(number(c, 3), number(c, 4), number(c, 5));
        if (clip) {
            if (glm::length(b) == 0.0) throw UsageError("--script: '" + c.text + "': the normal must not be zero");
            scene.clipPlanes = {{a, b, true}};
        } else {
            scene.cropBox = {glm::min(a, b), glm::max(a, b), true};
        }
    } else {
        throw UsageError("--script: '" + c.text + "': expected 'off' or six numbers");
    }
}

void nudge(ViewerState& s, const ScriptCommand& c, Runner) {
    bool all = true;
    if (c.args.size() == 8) {
        if (c.args[7] != "all" && c.args[7] != "phase") throw UsageError("--script: '" + c.text + "': expected all or phase");
        all = c.args[7] == "all";
    }
    nudgeRegistration(s, modality(s, c), {number(c, 1), number(c, 2), number(c, 3)}, {number(c, 4), number(c, 5), number(c, 6)}, all);
}

void registerMetric(ViewerState& s, const ScriptCommand& c, Runner) {
    if (c.args.size() > 1 && c.args[1] != "nmi" && c.args[1] != "lc2") throw UsageError("--script: '" + c.text + "': expected nmi or lc2");
    registerModality(s, modality(s, c), c.args.size() > 1 && c.args[1] == "lc2" ? fusion::RegistrationMetric::Lc2
                                                                                 : fusion::RegistrationMetric::Nmi);
}

void screenshot(ViewerState& s, const ScriptCommand& c, Runner) {
    ivec2 size{0, 0};
    std::size_t next = 1;
    if (c.args.size() > 1 && c.args[1] != "overwrite") {
        size = parseSize(c.args[1]);
        next = 2;
    }
    saveScreenshot(s, c.args[0], size, overwriteFlag(c, next));
}

void movie(ViewerState& s, const ScriptCommand& c, Runner) {
    MovieRequest r;
    r.file = c.args[0];
    std::size_t i = 1;
    if (c.args.size() > i && c.args[i] != "overwrite") r.cycles = number(c, i++);
    if (c.args.size() > i && c.args[i] != "overwrite") r.fps = number(c, i++);
    r.size = s.framebufferSize();
    if (c.args.size() > i && c.args[i] != "overwrite") r.size = parseSize(c.args[i++]);
    r.overwrite = overwriteFlag(c, i);
    startMovie(s, r);
}

void capture(ViewerState& s, const ScriptCommand& c, Runner) {
    io::writePng(s.renderView(s.framebufferSize()), c.args[0], overwriteFlag(c, 1));
    s.report("capture: " + c.args[0]);
}

void grab(ViewerState& s, const ScriptCommand& c, Runner) {
    s.pendingGrab = c.args[0];
    s.pendingGrabOverwrite = overwriteFlag(c, 1);
}

void panel(ViewerState& s, const ScriptCommand& c, Runner) {
    static const char* names[] = {"modalities", "playback", "camera", "views", "registration", "calibration", "measurements", "export", "help"};
    if (std::find(std::begin(names), std::end(names), c.args[0]) == std::end(names))
        throw UsageError("--script: '" + c.text + "': expected modalities, playback, camera, views, registration, calibration, measurements, export or help");
    if (c.args[0] == "help") s.showHelp = s.scrollToHelp = true;
    else s.openPanel = c.args[0];
}

void layout(ViewerState& s, const ScriptCommand& c, Runner) {
    const auto kind = fusion::parseLayout(c.args[0]);
    if (!kind) throw UsageError("--script: '" + c.text + "': expected 1, 1x2, 2x2, 1+3, plane or cardiac");
    setLayout(s, *kind);
}

void views(ViewerState& s, const ScriptCommand& c, Runner) {
    auto& slots = s.scene.workspace.views;
    try {
        slots.clear();
        for (const fusion::ViewSpec& v : fusion::parseViewList(c.args[0])) {
            fusion::ViewState state;
            state.spec = v;
            slots.push_back(state);
        }
    } catch (const std::invalid_argument& e) {
        throw UsageError("--script: '" + c.text + "': " + e.what());
    }
}

void click(ViewerState& s, const ScriptCommand& c, Runner) {
    const dvec2 pixel{number(c, 0), number(c, 1)};
    placeViewsAsCaptured(s);
    if (s.measuring.active) {  // a click of the measuring tool, as the mouse's
        if (!measuringClick(s, pixel)) throw UsageError("--script: '" + c.text + "': " + s.status.text);
    } else if (!clickSliceView(s, pixel) && !clickThreeDView(s, pixel))
        throw UsageError("--script: '" + c.text + "': neither a slice view nor the volume in a 3D view at that pixel");
}

void scroll(ViewerState& s, const ScriptCommand& c, Runner) {
    placeViewsAsCaptured(s);
    if (!scrollSliceView(s, {number(c, 0), number(c, 1)}, int(number(c, 2))))
        throw UsageError("--script: '" + c.text + "': no slice view at that pixel");
}

void overlay(ViewerState& s, const ScriptCommand& c, Runner) {
    const ModalityRef ref = modalityAt(s.scene, modality(s, c));
    fusion::LayerSliceStyle& style =
        ref.plane ? fusion::editPlaneStyle(s.scene.workspace, ref.index) : fusion::editVolumeStyle(s.scene.workspace, ref.index);
    const auto how = fusion::parseOverlayMode(c.args[1]);
    if (!how) throw UsageError("--script: '" + c.text + "': expected blend, checkerboard, fusion, edges, swipe or flicker");
    style.mode = *how;
    if (c.args.size() > 2) {
        const double x = number(c, 2);
        if (*how == fusion::OverlayMode::Checkerboard) style.checkerMm = std::max(x, 0.1);
        else if (*how == fusion::OverlayMode::Swipe) style.swipe = std::clamp(x, 0.0, 1.0);
        else if (*how == fusion::OverlayMode::Flicker) style.flickerHz = std::max(x, 0.01);
        else style.opacity = std::clamp(x, 0.0, 1.0);
    }
}

void mark(ViewerState& s, const ScriptCommand& c, Runner) {
    if (c.args[0] == "ed") markCardiacEvent(s, fusion::CardiacEvent::EndDiastole);
    else if (c.args[0] == "es") markCardiacEvent(s, fusion::CardiacEvent::EndSystole);
    else if (c.args[0] == "clear") clearCardiacEvents(s);
    else throw UsageError("--script: '" + c.text + "': expected ed, es or clear");
}

void stats(ViewerState& s, const ScriptCommand&, Runner) {
    std::printf("%s\n", viewerStatsLine(s).c_str());
    std::fflush(stdout);
}

void live(ViewerState& s, const ScriptCommand&, Runner) {
    if (!s.live) throw UsageError("--script: 'live': the scene has no live (igtl://) modality");
    for (const LiveStream& l : s.live->streams)
        std::printf("live: plane %zu %s: %s\n", l.plane, s.scene.planes[l.plane].source.c_str(), describeLiveStream(s, l).c_str());
    std::fflush(stdout);
}

// The script's own: a key has no frames to wait for.
ScriptRunner& runnerOf(const ScriptCommand& c, Runner runner) {
    if (!runner) throw std::logic_error("'" + c.text + "' runs only in a script");
    return *runner;
}

void liveWait(ViewerState& s, const ScriptCommand& c, Runner runner) {
    if (!s.live) throw UsageError("--script: 'live-wait': the scene has no live (igtl://) modality");
    runnerOf(c, runner).waitForLive(std::uint64_t(std::max(1.0, number(c, 0))), c.args.size() > 1 ? number(c, 1) : 30.0);
}

void liveConnect(ViewerState& s, const ScriptCommand& c, Runner) {
    const std::size_t i = c.args.size() > 1 ? std::size_t(std::max(0.0, number(c, 1))) : 0;
    if (!s.live || i >= s.live->streams.size()) throw UsageError("--script: '" + c.text + "': no such live stream");
    setLiveConnected(s, i, onOff(c, 0));
}

// The commands of the other script files (AdjustmentScript.cpp, ScriptLandmarks.cpp,
// ScriptMeasurements.cpp), which dispatch on the name among their own.
void adjustment(ViewerState& s, const ScriptCommand& c, Runner) { runAdjustmentCommand(s, c); }
void landmark(ViewerState& s, const ScriptCommand& c, Runner) { runLandmarkCommand(s, c); }
void measurement(ViewerState& s, const ScriptCommand& c, Runner) { runMeasurementCommand(s, c); }
// undo, redo: the measurement edits with the measuring tool on, else the landmark edits.
void undoRedo(ViewerState& s, const ScriptCommand& c, Runner) {
    if (!runMeasurementCommand(s, c)) runLandmarkCommand(s, c);
}
}  // namespace

const std::vector<ScriptCommandEntry>& scriptCommands() {
    using S = ViewerState&;
    using C = const ScriptCommand&;
    static const std::vector<ScriptCommandEntry> table = {
        {"play", 0, 0, "play                      start playback", [](S s, C, Runner) { s.clock.play(); }},
        {"pause", 0, 0, "pause                     stop playback", [](S s, C, Runner) { s.clock.pause(); }},
        {"toggle", 0, 0, "toggle                    play/pause", [](S s, C, Runner) { s.clock.toggle(); }},
        {"phase", 1, 1, "phase PHI                 scrub to phase PHI in [0,1) (pauses)", phase},
        {"frame", 1, 1, "frame K                   scrub to frame K of the reference modality (pauses)", frame},
        {"step", 1, 1, "step +N|-N                step N reference frames forward or back (pauses)", step},
        {"bpm", 1, 1, "bpm X                     heart rate", bpm},
        {"speed", 1, 1, "speed X                   playback speed factor", [](S s, C c, Runner) { s.clock.setSpeed(number(c, 0)); }},
        {"loop", 1, 1, "loop on|off               loop playback", [](S s, C c, Runner) { s.clock.setLoop(onOff(c, 0)); }},
        {"opacity", 2, 2, "opacity M X               opacity of modality M (index or name) to X", opacity},
        {"visible", 2, 2, "visible M on|off          show or hide modality M",
         [](S s, C c, Runner) { *fieldsOf(s.scene, modality(s, c)).visible = onOff(c, 1); }},
        {"interpolate", 2, 2, "interpolate M on|off      temporal interpolation of modality M",
         [](S s, C c, Runner) { *fieldsOf(s.scene, modality(s, c)).interpolateTime = onOff(c, 1); }},
        {"preset", 2, 2, "preset M NAME             transfer-function preset of volume M, windowed by its histogram", preset},
        {"window", 3, 3, "window M W L              window and level of plane M", window},
        {"colormap", 2, 2, "colormap M gray|hot|cool  colour map of plane M", colormap},
        {"shading", 2, 2, "shading M on|off          gradient shading of volume M", shading},
        {"mode", 1, 1, "mode composite|mip|minip  the 3D render mode", mode},
        {"cut", 2, 2, "cut M P|off               cut modality M open along plane P (its own clip plane), or not", cut},
        {"view", 1, 1, "view NAME                 anterior, posterior, left, right, superior, inferior", view},
        {"orbit", 2, 2, "orbit AZ EL               orbit the camera by degrees",
         [](S s, C c, Runner) { s.scene.camera.orbit(number(c, 0), number(c, 1)); }},
        {"zoom", 1, 1, "zoom F                    zoom by factor F", [](S s, C c, Runner) { s.scene.camera.zoom(number(c, 0)); }},
        {"reset", 0, 0, "reset                     the camera the scene opened with", [](S s, C, Runner) { s.scene.camera = s.home; }},
        {"clip", 1, 6, "clip off | clip PX PY PZ NX NY NZ   clip plane through P keeping the side N points to",
         [](S s, C c, Runner) { clipOrCrop(s, c, true); }},
        {"crop", 1, 6, "crop off | crop X0 Y0 Z0 X1 Y1 Z1   crop box in the world (mm)", [](S s, C c, Runner) { clipOrCrop(s, c, false); }},
        {"nudge", 7, 8, "nudge M TX TY TZ RX RY RZ [all|phase]   move modality M (mm, degrees)", nudge},
        {"landmarks", 1, 1, "landmarks M               modality registered by the landmark pairs", landmark},
        {"pick", 3, 3, "pick ref|mod X Y          place a landmark at pixel (X, Y) of the capture: a 3D view's first hit, or exactly that point of a slice or plane view", landmark},
        {"target", 0, 0, "target                    mark the last pair as a target (TRE)", landmark},
        {"landmark", 2, 6, "landmark delete K | target K on|off | move K ref|mod X Y Z   edit landmark pair K (1-based; LPS mm)", landmark},
        {"landmark-file", 1, 2, "landmark-file FILE [MOVING.mrk.json]   add the pairs of an MNI .tag (Volumes = 2, the MR first), a pairs text, or the MR's Slicer .mrk.json with the modality's", landmark},
        {"undo", 0, 0, "undo                      undo the last measurement edit (measuring tool on: key d) or landmark edit", undoRedo},
        {"redo", 0, 0, "redo                      redo the last undone measurement edit (measuring tool on) or landmark edit", undoRedo},
        {"fit", 0, 1, "fit [accept-poor]         fit the landmark pairs and apply the registration; a poor fit (FRE > 5 mm or TRE > 10 mm) only with accept-poor", landmark},
        {"measure", 6, 9, "measure NAME line|angle X1 Y1 X2 Y2 [X3 Y3] [phase]   a distance (or angle) between pixels of the capture, picked on the data; 'phase': at the MR frame shown only", measurement},
        {"unmeasure", 1, 1, "unmeasure NAME            delete measurement NAME", measurement},
        {"markups", 1, 2, "markups FILE [overwrite]  save the measurements as Slicer markups (.mrk.json)", measurement},
        {"hover", 2, 2, "hover X Y                 the mouse at window pixel (X, Y): the measurement being placed follows it", measurement},
        {"measure-table", 1, 2, "measure-table FILE [overwrite]   save each measurement's value at every MR frame (ED/ES marked) as CSV", measurement},
        {"register", 1, 2, "register M [nmi|lc2]      intensity registration of modality M to the MR, every phase", registerMetric},
        {"add", 1, 1, "add FILE                  add a plane, cine or volume file to the open scene", [](S s, C c, Runner) { addModality(s, c.args[0]); }},
        {"itk", 2, 3, "itk M FILE [overwrite]    save modality M's registration at this phase as ITK",
         [](S s, C c, Runner) { saveRegistrationItk(s, modality(s, c), c.args[1], overwriteFlag(c, 2)); }},
        {"save", 1, 2, "save FILE [overwrite]     save the session as a scene file",
         [](S s, C c, Runner) { saveSession(s, c.args[0], overwriteFlag(c, 1)); }},
        {"open", 1, 1, "open FILE                 open a scene or volume file",
         [](S s, C c, Runner) { s.loader = SceneLoader::open(std::filesystem::path(c.args[0])); }},
        {"screenshot", 1, 3, "screenshot FILE [WxH] [overwrite]   PNG + FILE.json sidecar", screenshot},
        {"movie", 1, 5, "movie FILE [CYCLES] [FPS] [WxH] [overwrite]   MP4/AVI export (waits for it); FPS left out or 0: one frame per acquired phase", movie},
        {"capture", 1, 2, "capture FILE [overwrite]  the view at window size with its annotations", capture},
        {"grab", 1, 2, "grab FILE [overwrite]     the whole window with its panels (for documentation)", grab},
        {"panel", 1, 1, "panel NAME                open a panel: modalities, playback, camera, views, registration, calibration, measurements, export, help", panel},
        {"annotations", 1, 1, "annotations on|off        annotations in the view, screenshots and movies",
         [](S s, C c, Runner) { s.view->setAnnotations(onOff(c, 0)); }},
        {"mark", 1, 1, "mark ed|es|clear          the frame shown is end-diastole / end-systole; clear: the data's", mark},
        {"layout", 1, 1, "layout 1|1x2|2x2|1+3|plane|cardiac   the views' layout", layout},
        {"views", 1, 1, "views V,V,...             the view of each slot: 3d, plane:N, axial, coronal, sagittal, oblique, acquired", views},
        {"cursor", 3, 3, "cursor X Y Z              move the world cursor to (X, Y, Z) mm",
         [](S s, C c, Runner) { s.scene.workspace.cursor = fusion::WorldCursor{{number(c, 0), number(c, 1), number(c, 2)}}; }},
        {"click", 2, 2, "click X Y                 a left click at window pixel (X, Y): moves the cursor there (slice view) or to the volume there (3D view of a layout); with the measuring tool on, places its next point", click},
        {"scroll", 3, 3, "scroll X Y N              N wheel notches at window pixel (X, Y): in a slice view, steps the slice", scroll},
        {"overlay", 2, 3, "overlay M MODE [X]        how modality M goes over the layers below in slice views: blend|checkerboard|fusion|edges|swipe|flicker, X = opacity, square mm, swipe fraction or Hz", overlay},
        {"drag", 5, 7, "drag M X0 Y0 X1 Y1 [move|rotate] [all|phase]   drag modality M from window pixel (X0, Y0) to (X1, Y1) in the slice or plane view there: move it in the view's plane, or rotate it about the cursor around the view's normal", adjustment},
        {"fan", 4, 4, "fan M apex|left|right|near|far X Y   move a handle of plane M's fan to window pixel (X, Y) of its plane view", adjustment},
        {"scale", 2, 3, "scale M mm-per-px X | depth X | clear   the pixel size of plane M (square pixels), from mm per pixel or the image depth in mm", adjustment},
        {"echo-view", 2, 2, "echo-view M acquired|psax|plax|a4c|a2c   lay plane M out in a standard echo view from the MR's axes, centred on the cursor", adjustment},
        {"rpeak", 1, 2, "rpeak M [K|clear]        mark an R peak on plane M's cine at the frame shown (or frame K of the file), or clear them", adjustment},
        {"beat", 2, 2, "beat M B                  the marked beat of plane M that plays (0: from the first R peak to the second)", adjustment},
        {"key", 1, 1, "key K                     press key K (a letter, a digit, tab or space) as in the window: key m starts a movie as M does",
         [](S s, C c, Runner) { pressKey(s, keyCode(c), 0); }},
        {"stats", 0, 0, "stats                     print frames, clock, frame shown, GL errors, memory, frames resident and still reading (soak tests)", stats, true},
        {"wait", 1, 1, "wait N                    draw N frames",
         [](S, C c, Runner r) { runnerOf(c, r).waitFrames(std::max(0, int(number(c, 0)))); }, true},
        {"select", 1, 1, "select M                  select modality M in the Modalities panel (its settings and, for a live plane, its stream)",
         [](S s, C c, Runner) { s.selected = modality(s, c); }},
        {"live", 0, 0, "live                      print each live stream's status: connected, fps, latency, drops, the frame shown and its phase", live},
        {"live-wait", 1, 2, "live-wait N [S]           draw until N images have come on the first live stream and one since is shown, or the newest (at most S seconds, 30 by default)", liveWait},
        {"live-connect", 1, 2, "live-connect on|off [I]   connect or disconnect live stream I (0 by default)", liveConnect},
        {"quit", 0, 0, "quit                      close the viewer", [](S s, C, Runner) { s.quit = true; }},
    };
    return table;
}

}  // namespace phasecast::app
