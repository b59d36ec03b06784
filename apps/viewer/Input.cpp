// Mouse and keys of the view (ImGui gets them first when a panel has the focus).
#include "viewer/Modality.h"
#include "viewer/Script.h"
#include "viewer/ViewerState.h"

#include "io/InputError.h"
#include "io/output/OutputError.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>
#include <ctime>

namespace phasecast::app {

namespace {

ViewerState* stateOf(GLFWwindow* w) { return static_cast<ViewerState*>(glfwGetWindowUserPointer(w)); }

// phasecast-DATE-TIME.EXT in the working folder, -2, -3, ... after it when taken: what a key
// press writes, never a file that is there already.
std::filesystem::path uniqueOutputName(const std::string& extension) {
    const std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    std::filesystem::path p = std::string("phasecast-") + stamp + extension;
    // A movie without a codec is written as NAME_frames/: that name is taken too.
    const auto taken = [](const std::filesystem::path& q) {
        std::error_code ec;
        return std::filesystem::exists(q, ec) || std::filesystem::exists(q.stem().string() + "_frames", ec);
    };
    for (int i = 2; taken(p); ++i) p = std::string("phasecast-") + stamp + "-" + std::to_string(i) + extension;
    return p;
}

std::filesystem::path uniqueScreenshotName() { return uniqueOutputName(".png"); }

// Cursor (window coordinates) to framebuffer pixels: they differ on high-DPI screens.
dvec2 framebufferPixel(const ViewerState& s, double x, double y) {
    int w = 1, h = 1;
    glfwGetWindowSize(s.window, &w, &h);
    const ivec2 fb = s.framebufferSize();
    return {x * fb.x / std::max(w, 1), y * fb.y / std::max(h, 1)};
}

// Alt + arrows / Page Up / Page Down: the selected modality 0.1 mm along L (left, right),
// P (up, down) and S (page keys); with Shift, 0.1 degree about those axes. Per phase or for all
// phases as the registration panel says.
void fineNudge(ViewerState& s, int axis, double sign, bool rotate) {
    if (s.selected == 0 || s.selected >= modalityCount(s.scene)) {
        s.report("select a modality other than the reference to move it");
        return;
    }
    dvec3 t(0.0), r(0.0);
    (rotate ? r : t)[axis] = 0.1 * sign;
    nudgeRegistration(s, s.selected, t, r, s.nudgeAllPhases);
}

template <int Axis, int Sign, bool Rotate> void nudgeKey(ViewerState& s) { fineNudge(s, Axis, Sign, Rotate); }

void toggleClipPlane(ViewerState& s) {
    if (s.scene.clipPlanes.empty()) moveClipPlane(s, 0);
    else s.scene.clipPlanes[0].enabled = !s.scene.clipPlanes[0].enabled;
}

void toggleCropBox(ViewerState& s) {
    if (!s.scene.cropBox.enabled && s.scene.cropBox.hi.x > 1e8) {
        const auto [lo, hi] = s.scene.worldBounds();
        s.scene.cropBox = {lo, hi, true};
    } else {
        s.scene.cropBox.enabled = !s.scene.cropBox.enabled;
    }
}

void toggleLandmarking(ViewerState& s) {
    stopMeasuring(s);  // a click places one thing
    s.landmarks.mode = s.landmarks.mode == Landmarking::Mode::Off ? Landmarking::Mode::Reference : Landmarking::Mode::Off;
    s.report(s.landmarks.mode == Landmarking::Mode::Off ? "landmarks: off" : "landmarks: click a point on the reference volume");
}

// Ctrl+Z undoes, Ctrl+Shift+Z (or Ctrl+Y) redoes: measurement edits with the tool on, else landmark edits.
template <bool Redo> void undoKey(ViewerState& s) { s.measuring.active ? undoMeasurementEdit(s, Redo) : undoLandmarkEdit(s, Redo); }

void startMovieKey(ViewerState& s) {
    if (s.movie) return;
    // As S does for a screenshot: a new timestamped name, never an existing file, at the view's
    // size (even, as the MP4 codec needs), every acquired phase by default.
    MovieRequest r;
    r.file = uniqueOutputName(".mp4");
    r.cycles = s.form.cycles;
    r.fps = s.form.framePerPhase ? 0.0 : s.form.fps;
    r.size = movieSizeOfView(s);
    startMovie(s, r);
}

void nextLayout(ViewerState& s) {
    const fusion::LayoutKind next = fusion::LayoutKind((int(s.scene.workspace.layout) + 1) % fusion::LayoutCount);
    setLayout(s, next);
    s.report(std::string("layout ") + fusion::layoutName(next));
}

void toggleHelp(ViewerState& s) {
    s.showHelp = !s.showHelp;
    s.scrollToHelp = s.showHelp;
    if (s.showHelp) s.showUi = true;  // the help is a section of the side panel
}

// Esc: the innermost thing going on stops; with nothing going on, the viewer closes.
void escape(ViewerState& s) {
    if (s.movie) {
        s.movie.reset();
        s.report("movie export cancelled");
    } else if (!s.measuring.points.empty()) {
        s.measuring.points.clear();  // the measurement being placed goes; the tool stays
        s.measuring.hover.reset();
    } else if (s.measuring.active) {
        stopMeasuring(s);
        s.report("measure: off");
    } else if (s.landmarks.mode != Landmarking::Mode::Off) {
        s.landmarks.mode = Landmarking::Mode::Off;
    } else {
        glfwSetWindowShouldClose(s.window, GLFW_TRUE);
    }
}

// One key with the modifiers it needs, and what it does: a script command line, run through the
// command table (Script.h), where one says it; else an action of its own.
struct KeyBinding {
    int key;
    int mods;  // GLFW_MOD_*: all must be held; others may be too
    const char* command;
    void (*action)(ViewerState&) = nullptr;
};

constexpr int Shift = GLFW_MOD_SHIFT, Ctrl = GLFW_MOD_CONTROL, Alt = GLFW_MOD_ALT;

// One line of the help panel: the keys (or mouse gesture) it names, what they do, and the
// bindings (none for the mouse: its callbacks are below).
struct KeyRow {
    const char* keys;
    const char* help;
    std::vector<KeyBinding> bindings;
};

using A = ViewerState&;

const std::vector<KeyRow>& keyTable() {
    static const std::vector<KeyRow> table = {
        {"Left drag", "orbit the camera about its target (3D view)", {}},
        {"Left click / drag in a slice view", "move the world cursor there: every slice view follows", {}},
        {"Left click in a 3D view (layouts)", "move the cursor to the volume's first opaque point there", {}},
        {"Wheel in a slice view", "step the slice by one voxel (acquired: one slice)", {}},
        {"V", "next layout: 1, 1x2, 2x2, 1+3, plane, cardiac", {{GLFW_KEY_V, 0, nullptr, nextLayout}}},
        {"Right drag / wheel", "zoom", {}},
        {"Middle drag / Shift+left drag", "pan", {}},
        {"Ctrl+left drag", "move the clip plane along its normal (3D view)", {}},
        {"Ctrl+left drag in a slice view", "move the selected modality in the view's plane (or drag the square handle)", {}},
        {"Ctrl+Shift+left drag in a slice view", "rotate the selected modality about the cursor (or drag the ring)", {}},
        {"Space", "play / pause", {{GLFW_KEY_SPACE, 0, "toggle"}}},
        {"Left / Right", "step one phase back / forward (pauses)", {{GLFW_KEY_LEFT, 0, "step -1"}, {GLFW_KEY_RIGHT, 0, "step +1"}}},
        {"Up / Down", "heart rate +5 / -5 bpm",
         {{GLFW_KEY_UP, 0, nullptr, [](A s) { s.clock.setHeartRate(std::min(400.0, s.clock.heartRate() + 5)); }},
          {GLFW_KEY_DOWN, 0, nullptr, [](A s) { s.clock.setHeartRate(std::max(5.0, s.clock.heartRate() - 5)); }}}},
        {"Shift+arrows", "orbit by 5 degrees",
         {{GLFW_KEY_RIGHT, Shift, "orbit 5 0"}, {GLFW_KEY_LEFT, Shift, "orbit -5 0"}, {GLFW_KEY_UP, Shift, "orbit 0 5"}, {GLFW_KEY_DOWN, Shift, "orbit 0 -5"}}},
        {"Ctrl+arrows", "pan",
         {{GLFW_KEY_RIGHT, Ctrl, nullptr, [](A s) { s.scene.camera.pan(-0.05, 0); }},
          {GLFW_KEY_LEFT, Ctrl, nullptr, [](A s) { s.scene.camera.pan(0.05, 0); }},
          {GLFW_KEY_UP, Ctrl, nullptr, [](A s) { s.scene.camera.pan(0, -0.05); }},
          {GLFW_KEY_DOWN, Ctrl, nullptr, [](A s) { s.scene.camera.pan(0, 0.05); }}}},
        // 0.9090909090909091 is 1 / 1.1 exactly (the shortest decimal that reads back as it).
        {"+ / -", "zoom in / out",
         {{GLFW_KEY_EQUAL, 0, "zoom 1.1"}, {GLFW_KEY_KP_ADD, 0, "zoom 1.1"}, {GLFW_KEY_MINUS, 0, "zoom 0.9090909090909091"},
          {GLFW_KEY_KP_SUBTRACT, 0, "zoom 0.9090909090909091"}}},
        {"1 ... 6", "anterior, posterior, left, right, superior, inferior view",
         {{GLFW_KEY_1, 0, "view anterior"}, {GLFW_KEY_2, 0, "view posterior"}, {GLFW_KEY_3, 0, "view left"},
          {GLFW_KEY_4, 0, "view right"}, {GLFW_KEY_5, 0, "view superior"}, {GLFW_KEY_6, 0, "view inferior"}}},
        {"R", "reset the camera", {{GLFW_KEY_R, 0, "reset"}}},
        {"C", "clip plane on/off (a new one faces the view)", {{GLFW_KEY_C, 0, nullptr, toggleClipPlane}}},
        {"Page Up / Page Down", "move the clip plane 2 mm (Shift: 10 mm)",
         {{GLFW_KEY_PAGE_UP, 0, nullptr, [](A s) { moveClipPlane(s, 2); }}, {GLFW_KEY_PAGE_DOWN, 0, nullptr, [](A s) { moveClipPlane(s, -2); }},
          {GLFW_KEY_PAGE_UP, Shift, nullptr, [](A s) { moveClipPlane(s, 10); }},
          {GLFW_KEY_PAGE_DOWN, Shift, nullptr, [](A s) { moveClipPlane(s, -10); }}}},
        {"B", "crop box on/off", {{GLFW_KEY_B, 0, nullptr, toggleCropBox}}},
        {"L", "landmark mode: click the reference (slice view or 3D), then the modality", {{GLFW_KEY_L, 0, nullptr, toggleLandmarking}}},
        {"D", "measure: distance (2 clicks on the data), again: angle (3 clicks), again: off", {{GLFW_KEY_D, 0, nullptr, cycleMeasuringTool}}},
        {"Backspace / Delete (measuring)", "remove the last point placed / delete the selected measurement",
         {{GLFW_KEY_BACKSPACE, 0, nullptr, [](A s) { dropLastMeasuringPoint(s); }},
          {GLFW_KEY_DELETE, 0, nullptr, [](A s) {
               if (s.measuring.active) deleteMeasurement(s, s.measuring.selected);
           }}}},
        {"Ctrl+Z / Ctrl+Shift+Z, Ctrl+Y", "undo / redo the last measurement edit (measuring) or landmark edit",
         {{GLFW_KEY_Z, Ctrl, nullptr, undoKey<false>}, {GLFW_KEY_Z, Ctrl | Shift, nullptr, undoKey<true>}, {GLFW_KEY_Y, Ctrl, nullptr, undoKey<true>}}},
        {"Alt + arrows, Page Up/Down", "move the selected modality 0.1 mm along L, P, S (Shift: rotate 0.1 degree)",
         {{GLFW_KEY_RIGHT, Alt, nullptr, nudgeKey<0, 1, false>}, {GLFW_KEY_LEFT, Alt, nullptr, nudgeKey<0, -1, false>},
          {GLFW_KEY_UP, Alt, nullptr, nudgeKey<1, 1, false>}, {GLFW_KEY_DOWN, Alt, nullptr, nudgeKey<1, -1, false>},
          {GLFW_KEY_PAGE_UP, Alt, nullptr, nudgeKey<2, 1, false>}, {GLFW_KEY_PAGE_DOWN, Alt, nullptr, nudgeKey<2, -1, false>},
          {GLFW_KEY_RIGHT, Alt | Shift, nullptr, nudgeKey<0, 1, true>}, {GLFW_KEY_LEFT, Alt | Shift, nullptr, nudgeKey<0, -1, true>},
          {GLFW_KEY_UP, Alt | Shift, nullptr, nudgeKey<1, 1, true>}, {GLFW_KEY_DOWN, Alt | Shift, nullptr, nudgeKey<1, -1, true>},
          {GLFW_KEY_PAGE_UP, Alt | Shift, nullptr, nudgeKey<2, 1, true>}, {GLFW_KEY_PAGE_DOWN, Alt | Shift, nullptr, nudgeKey<2, -1, true>}}},
        {"S", "screenshot of the view at its size on screen (new file name, with JSON sidecar)",
         {{GLFW_KEY_S, 0, nullptr, [](A s) { saveScreenshot(s, uniqueScreenshotName(), {0, 0}, io::Overwrite::No); }}}},
        {"Ctrl+S", "save the session (scene file)",
         {{GLFW_KEY_S, Ctrl, nullptr, [](A s) { saveSession(s, s.form.sessionFile, s.form.overwrite ? io::Overwrite::Yes : io::Overwrite::No); }}}},
        {"M", "export a movie with the Export panel's settings", {{GLFW_KEY_M, 0, nullptr, startMovieKey}}},
        {"A", "annotations on / off (view, screenshots, movies)",
         {{GLFW_KEY_A, 0, nullptr, [](A s) { s.view->setAnnotations(!s.view->annotations()); }}}},
        {"E / Shift+E", "mark the frame shown as end-diastole / end-systole", {{GLFW_KEY_E, 0, "mark ed"}, {GLFW_KEY_E, Shift, "mark es"}}},
        {"Tab", "hide / show the panels (the view takes the window)", {{GLFW_KEY_TAB, 0, nullptr, [](A s) { s.showUi = !s.showUi; }}}},
        {"H / F1", "this help", {{GLFW_KEY_H, 0, nullptr, toggleHelp}, {GLFW_KEY_F1, 0, nullptr, toggleHelp}}},
        {"Esc", "cancel an export, drop the measurement being placed, leave measuring or landmark mode, or quit",
         {{GLFW_KEY_ESCAPE, 0, nullptr, escape}}},
    };
    return table;
}

// The binding of `key` whose modifiers are all held and weigh the most (Alt 4, Shift 2, Ctrl 1:
// Alt+arrows nudge whatever else is held, Shift+Ctrl+arrows orbit); the first of equals.
const KeyBinding* findBinding(int key, int mods) {
    const auto weight = [](int m) { return (m & Alt ? 4 : 0) + (m & Shift ? 2 : 0) + (m & Ctrl ? 1 : 0); };
    const KeyBinding* best = nullptr;
    for (const KeyRow& row : keyTable())
        for (const KeyBinding& b : row.bindings)
            if (b.key == key && (b.mods & mods) == b.mods && (!best || weight(b.mods) > weight(best->mods))) best = &b;
    return best;
}

void onKey(ViewerState& s, int key, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard) return;
    if (!s.sceneReady) return;
    const KeyBinding* b = findBinding(key, mods);
    if (!b) return;
    try {
        if (b->action) b->action(s);
        else
            for (const ScriptCommand& c : parseScript(b->command)) runCommand(s, c);
    } catch (const io::InputError& e) {
        s.report(e.what(), true);
    } catch (const io::OutputError& e) {
        s.report(e.what(), true);
    } catch (const std::invalid_argument& e) {
        s.report(e.what(), true);
    }
}

void onMouseButton(ViewerState& s, int button, int action, int mods) {
    if (action == GLFW_PRESS) {
        if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse) return;
        glfwGetCursorPos(s.window, &s.pointer.lastX, &s.pointer.lastY);
        if (button == GLFW_MOUSE_BUTTON_LEFT && s.sceneReady && s.measuring.active) {
            measuringClick(s, framebufferPixel(s, s.pointer.lastX, s.pointer.lastY));  // the views as the last frame placed them
            return;
        }
        if (button == GLFW_MOUSE_BUTTON_LEFT && s.sceneReady && s.landmarks.mode != Landmarking::Mode::Off) {
            // The views as the last frame placed them in the window (docked).
            pickLandmark(s, s.landmarks.mode == Landmarking::Mode::Reference, framebufferPixel(s, s.pointer.lastX, s.pointer.lastY),
                         s.framebufferSize());
            return;
        }
        // A handle, or Ctrl(+Shift)+drag in a slice view: the selected modality (or the fan) moves.
        if (button == GLFW_MOUSE_BUTTON_LEFT && s.sceneReady &&
            beginAdjustmentDrag(s, framebufferPixel(s, s.pointer.lastX, s.pointer.lastY), mods & GLFW_MOD_CONTROL, mods & GLFW_MOD_SHIFT))
            return;
        // In a slice view the left button moves the world cursor (and drags it); the camera
        // belongs to the 3D view.
        if (button == GLFW_MOUSE_BUTTON_LEFT && s.sceneReady && clickSliceView(s, framebufferPixel(s, s.pointer.lastX, s.pointer.lastY))) {
            s.pointer.cursorDragSlot = 1;
            return;
        }
        s.pointer.pressX = s.pointer.lastX, s.pointer.pressY = s.pointer.lastY;
        s.pointer.dragButton = button;
        s.pointer.dragMovesClipPlane = (mods & GLFW_MOD_CONTROL) && button == GLFW_MOUSE_BUTTON_LEFT;
        if ((mods & GLFW_MOD_SHIFT) && button == GLFW_MOUSE_BUTTON_LEFT) s.pointer.dragButton = GLFW_MOUSE_BUTTON_MIDDLE;
    } else {
        // A left click that did not drag, in a 3D view beside slice views: the cursor goes to
        // the volume under it (the camera has not moved: orbiting needs a drag).
        if (button == GLFW_MOUSE_BUTTON_LEFT && s.pointer.dragButton == GLFW_MOUSE_BUTTON_LEFT && !s.pointer.dragMovesClipPlane && s.sceneReady &&
            std::abs(s.pointer.lastX - s.pointer.pressX) + std::abs(s.pointer.lastY - s.pointer.pressY) < 3.0)
            clickThreeDView(s, framebufferPixel(s, s.pointer.lastX, s.pointer.lastY));
        s.pointer.dragButton = -1;
        s.pointer.cursorDragSlot = -1;
        endAdjustmentDrag(s);
    }
}

void onCursor(ViewerState& s, double x, double y) {
    const double dx = x - s.pointer.lastX, dy = y - s.pointer.lastY;
    s.pointer.lastX = x;
    s.pointer.lastY = y;
    if (s.sceneReady && s.measuring.active) measuringHover(s, framebufferPixel(s, x, y));
    if (s.sceneReady && moveAdjustmentDrag(s, framebufferPixel(s, x, y))) return;
    if (s.pointer.cursorDragSlot >= 0 && s.sceneReady) {
        clickSliceView(s, framebufferPixel(s, x, y));
        return;
    }
    if (s.pointer.dragButton < 0 || !s.sceneReady) return;
    int w = 0, h = 0;
    glfwGetWindowSize(s.window, &w, &h);
    fusion::Camera& cam = s.scene.camera;
    if (s.pointer.dragMovesClipPlane) moveClipPlane(s, -dy * 0.25);
    else if (s.pointer.dragButton == GLFW_MOUSE_BUTTON_LEFT) cam.orbit(dx * 0.4, -dy * 0.4);
    else if (s.pointer.dragButton == GLFW_MOUSE_BUTTON_RIGHT) cam.zoom(std::pow(1.005, -dy));
    else if (s.pointer.dragButton == GLFW_MOUSE_BUTTON_MIDDLE) cam.pan(dx / std::max(h, 1), dy / std::max(h, 1));
}

}  // namespace

void pressKey(ViewerState& s, int key, int mods) { onKey(s, key, GLFW_PRESS, mods); }

void installInputCallbacks(ViewerState& s) {
    glfwSetWindowUserPointer(s.window, &s);
    glfwSetKeyCallback(s.window, [](GLFWwindow* w, int k, int, int a, int m) { onKey(*stateOf(w), k, a, m); });
    glfwSetMouseButtonCallback(s.window, [](GLFWwindow* w, int b, int a, int m) { onMouseButton(*stateOf(w), b, a, m); });
    glfwSetCursorPosCallback(s.window, [](GLFWwindow* w, double x, double y) { onCursor(*stateOf(w), x, y); });
    glfwSetScrollCallback(s.window, [](GLFWwindow* w, double, double dy) {
        if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse) return;
        ViewerState& s = *stateOf(w);
        if (!s.sceneReady) return;
        // Over a slice view the wheel steps the slice (one voxel or acquired slice a notch).
        const dvec2 pixel = framebufferPixel(s, s.pointer.lastX, s.pointer.lastY);
        const int notches = int(std::lround(dy));
        if (notches != 0 && scrollSliceView(s, pixel, notches)) return;
        s.scene.camera.zoom(std::pow(1.1, dy));
    });
}

const std::vector<Shortcut>& shortcuts() {
    static const std::vector<Shortcut> list = [] {
        std::vector<Shortcut> out;
        for (const KeyRow& row : keyTable()) out.push_back({row.keys, row.help});
        return out;
    }();
    return list;
}

}  // namespace phasecast::app
