// Mouse and keys of the view (ImGui gets them first when a panel has the focus).
#include "viewer/Modality.h"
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
static bool fineNudge(ViewerState& s, int key, bool rotate) {
    int axis = -1;
    double sign = 1.0;
    switch (key) {
    case GLFW_KEY_RIGHT: axis = 0; break;
    case GLFW_KEY_LEFT: axis = 0, sign = -1.0; break;
    case GLFW_KEY_UP: axis = 1; break;
    case GLFW_KEY_DOWN: axis = 1, sign = -1.0; break;
    case GLFW_KEY_PAGE_UP: axis = 2; break;
    case GLFW_KEY_PAGE_DOWN: axis = 2, sign = -1.0; break;
    default: return false;
    }
    if (s.selected == 0 || s.selected >= modalityCount(s.scene)) {
        s.report("select a modality other than the reference to move it");
        return true;
    }
    dvec3 t(0.0), r(0.0);
    (rotate ? r : t)[axis] = 0.1 * sign;
    nudgeRegistration(s, s.selected, t, r, s.nudgeAllPhases);
    return true;
}

void onKey(ViewerState& s, int key, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard) return;
    if (!s.sceneReady) return;
    const bool shift = mods & GLFW_MOD_SHIFT, ctrl = mods & GLFW_MOD_CONTROL;
    fusion::Camera& cam = s.scene.camera;
    try {
        if ((mods & GLFW_MOD_ALT) && fineNudge(s, key, shift)) return;
        switch (key) {
        case GLFW_KEY_SPACE: s.clock.toggle(); break;
        case GLFW_KEY_RIGHT:
            if (shift) cam.orbit(5, 0);
            else if (ctrl) cam.pan(-0.05, 0);
            else stepPhase(s, +1);
            break;
        case GLFW_KEY_LEFT:
            if (shift) cam.orbit(-5, 0);
            else if (ctrl) cam.pan(0.05, 0);
            else stepPhase(s, -1);
            break;
        case GLFW_KEY_UP:
            if (shift) cam.orbit(0, 5);
            else if (ctrl) cam.pan(0, -0.05);
            else s.clock.setHeartRate(std::min(400.0, s.clock.heartRate() + 5));
            break;
        case GLFW_KEY_DOWN:
            if (shift) cam.orbit(0, -5);
            else if (ctrl) cam.pan(0, 0.05);
            else s.clock.setHeartRate(std::max(5.0, s.clock.heartRate() - 5));
            break;
        case GLFW_KEY_EQUAL:
        case GLFW_KEY_KP_ADD: cam.zoom(1.1); break;
        case GLFW_KEY_MINUS:
        case GLFW_KEY_KP_SUBTRACT: cam.zoom(1 / 1.1); break;
        case GLFW_KEY_1: case GLFW_KEY_2: case GLFW_KEY_3: case GLFW_KEY_4: case GLFW_KEY_5: case GLFW_KEY_6:
            applyStandardView(s, fusion::AnatomicalView(key - GLFW_KEY_1));
            break;
        case GLFW_KEY_R: cam = s.home; break;
        case GLFW_KEY_C:
            if (s.scene.clipPlanes.empty()) moveClipPlane(s, 0);
            else s.scene.clipPlanes[0].enabled = !s.scene.clipPlanes[0].enabled;
            break;
        case GLFW_KEY_PAGE_UP: moveClipPlane(s, shift ? 10 : 2); break;
        case GLFW_KEY_PAGE_DOWN: moveClipPlane(s, shift ? -10 : -2); break;
        case GLFW_KEY_B:
            if (!s.scene.cropBox.enabled && s.scene.cropBox.hi.x > 1e8) {
                const auto [lo, hi] = s.scene.worldBounds();
                s.scene.cropBox = {lo, hi, true};
            } else {
                s.scene.cropBox.enabled = !s.scene.cropBox.enabled;
            }
            break;
        case GLFW_KEY_D: cycleMeasuringTool(s); break;
        case GLFW_KEY_BACKSPACE: dropLastMeasuringPoint(s); break;
        case GLFW_KEY_DELETE:
            if (s.measuring.active) deleteMeasurement(s, s.measuring.selected);
            break;
        case GLFW_KEY_L:
            stopMeasuring(s);  // a click places one thing
            s.landmarks.mode = s.landmarks.mode == Landmarking::Mode::Off ? Landmarking::Mode::Reference : Landmarking::Mode::Off;
            s.report(s.landmarks.mode == Landmarking::Mode::Off ? "landmarks: off" : "landmarks: click a point on the reference volume");
            break;
        case GLFW_KEY_Z:  // Ctrl+Z undoes, Ctrl+Shift+Z redoes: measurement edits with the tool on, else landmark edits
            if (ctrl) s.measuring.active ? undoMeasurementEdit(s, shift) : undoLandmarkEdit(s, shift);
            break;
        case GLFW_KEY_Y:
            if (ctrl) s.measuring.active ? undoMeasurementEdit(s, true) : undoLandmarkEdit(s, true);
            break;
        case GLFW_KEY_S:
            if (ctrl) saveSession(s, s.form.sessionFile, s.form.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
            else saveScreenshot(s, uniqueScreenshotName(), {0, 0}, io::Overwrite::No);
            break;
        case GLFW_KEY_M:
            if (!s.movie) {
                // As S does for a screenshot: a new timestamped name, never an existing file, at
                // the view's size (even, as the MP4 codec needs), every acquired phase by default.
                MovieRequest r;
                r.file = uniqueOutputName(".mp4");
                r.cycles = s.form.cycles;
                r.fps = s.form.framePerPhase ? 0.0 : s.form.fps;
                r.size = movieSizeOfView(s);
                startMovie(s, r);
            }
            break;
        case GLFW_KEY_TAB: s.showUi = !s.showUi; break;
        case GLFW_KEY_V: {
            const fusion::LayoutKind next = fusion::LayoutKind((int(s.scene.workspace.layout) + 1) % fusion::LayoutCount);
            setLayout(s, next);
            s.report(std::string("layout ") + fusion::layoutName(next));
            break;
        }
        case GLFW_KEY_H:
        case GLFW_KEY_F1:
            s.showHelp = !s.showHelp;
            s.scrollToHelp = s.showHelp;
            if (s.showHelp) s.showUi = true;  // the help is a section of the side panel
            break;
        case GLFW_KEY_A: s.view->setAnnotations(!s.view->annotations()); break;
        case GLFW_KEY_E: markCardiacEvent(s, shift ? fusion::CardiacEvent::EndSystole : fusion::CardiacEvent::EndDiastole); break;
        case GLFW_KEY_ESCAPE:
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
            break;
        default: break;
        }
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
        glfwGetCursorPos(s.window, &s.lastX, &s.lastY);
        if (button == GLFW_MOUSE_BUTTON_LEFT && s.sceneReady && s.measuring.active) {
            measuringClick(s, framebufferPixel(s, s.lastX, s.lastY));  // the views as the last frame placed them
            return;
        }
        if (button == GLFW_MOUSE_BUTTON_LEFT && s.sceneReady && s.landmarks.mode != Landmarking::Mode::Off) {
            // The views as the last frame placed them in the window (docked).
            pickLandmark(s, s.landmarks.mode == Landmarking::Mode::Reference, framebufferPixel(s, s.lastX, s.lastY),
                         s.framebufferSize());
            return;
        }
        // A handle, or Ctrl(+Shift)+drag in a slice view: the selected modality (or the fan) moves.
        if (button == GLFW_MOUSE_BUTTON_LEFT && s.sceneReady &&
            beginAdjustmentDrag(s, framebufferPixel(s, s.lastX, s.lastY), mods & GLFW_MOD_CONTROL, mods & GLFW_MOD_SHIFT))
            return;
        // In a slice view the left button moves the world cursor (and drags it); the camera
        // belongs to the 3D view.
        if (button == GLFW_MOUSE_BUTTON_LEFT && s.sceneReady && clickSliceView(s, framebufferPixel(s, s.lastX, s.lastY))) {
            s.cursorDragSlot = 1;
            return;
        }
        s.pressX = s.lastX, s.pressY = s.lastY;
        s.dragButton = button;
        s.dragMovesClipPlane = (mods & GLFW_MOD_CONTROL) && button == GLFW_MOUSE_BUTTON_LEFT;
        if ((mods & GLFW_MOD_SHIFT) && button == GLFW_MOUSE_BUTTON_LEFT) s.dragButton = GLFW_MOUSE_BUTTON_MIDDLE;
    } else {
        // A left click that did not drag, in a 3D view beside slice views: the cursor goes to
        // the volume under it (the camera has not moved: orbiting needs a drag).
        if (button == GLFW_MOUSE_BUTTON_LEFT && s.dragButton == GLFW_MOUSE_BUTTON_LEFT && !s.dragMovesClipPlane && s.sceneReady &&
            std::abs(s.lastX - s.pressX) + std::abs(s.lastY - s.pressY) < 3.0)
            clickThreeDView(s, framebufferPixel(s, s.lastX, s.lastY));
        s.dragButton = -1;
        s.cursorDragSlot = -1;
        endAdjustmentDrag(s);
    }
}

void onCursor(ViewerState& s, double x, double y) {
    const double dx = x - s.lastX, dy = y - s.lastY;
    s.lastX = x;
    s.lastY = y;
    if (s.sceneReady && s.measuring.active) measuringHover(s, framebufferPixel(s, x, y));
    if (s.sceneReady && moveAdjustmentDrag(s, framebufferPixel(s, x, y))) return;
    if (s.cursorDragSlot >= 0 && s.sceneReady) {
        clickSliceView(s, framebufferPixel(s, x, y));
        return;
    }
    if (s.dragButton < 0 || !s.sceneReady) return;
    int w = 0, h = 0;
    glfwGetWindowSize(s.window, &w, &h);
    fusion::Camera& cam = s.scene.camera;
    if (s.dragMovesClipPlane) moveClipPlane(s, -dy * 0.25);
    else if (s.dragButton == GLFW_MOUSE_BUTTON_LEFT) cam.orbit(dx * 0.4, -dy * 0.4);
    else if (s.dragButton == GLFW_MOUSE_BUTTON_RIGHT) cam.zoom(std::pow(1.005, -dy));
    else if (s.dragButton == GLFW_MOUSE_BUTTON_MIDDLE) cam.pan(dx / std::max(h, 1), dy / std::max(h, 1));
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
        const dvec2 pixel = framebufferPixel(s, s.lastX, s.lastY);
        const int notches = int(std::lround(dy));
        if (notches != 0 && scrollSliceView(s, pixel, notches)) return;
        s.scene.camera.zoom(std::pow(1.1, dy));
    });
}

const std::vector<Shortcut>& shortcuts() {
    static const std::vector<Shortcut> list = {
        {"Left drag", "orbit the camera about its target (3D view)"},
        {"Left click / drag in a slice view", "move the world cursor there: every slice view follows"},
        {"Left click in a 3D view (layouts)", "move the cursor to the volume's first opaque point there"},
        {"Wheel in a slice view", "step the slice by one voxel (acquired: one slice)"},
        {"V", "next layout: 1, 1x2, 2x2, 1+3, plane, cardiac"},
        {"Right drag / wheel", "zoom"},
        {"Middle drag / Shift+left drag", "pan"},
        {"Ctrl+left drag", "move the clip plane along its normal (3D view)"},
        {"Ctrl+left drag in a slice view", "move the selected modality in the view's plane (or drag the square handle)"},
        {"Ctrl+Shift+left drag in a slice view", "rotate the selected modality about the cursor (or drag the ring)"},
        {"Space", "play / pause"},
        {"Left / Right", "step one phase back / forward (pauses)"},
        {"Up / Down", "heart rate +5 / -5 bpm"},
        {"Shift+arrows", "orbit by 5 degrees"},
        {"Ctrl+arrows", "pan"},
        {"+ / -", "zoom in / out"},
        {"1 ... 6", "anterior, posterior, left, right, superior, inferior view"},
        {"R", "reset the camera"},
        {"C", "clip plane on/off (a new one faces the view)"},
        {"Page Up / Page Down", "move the clip plane 2 mm (Shift: 10 mm)"},
        {"B", "crop box on/off"},
        {"L", "landmark mode: click the reference (slice view or 3D), then the modality"},
        {"D", "measure: distance (2 clicks on the data), again: angle (3 clicks), again: off"},
        {"Backspace / Delete (measuring)", "remove the last point placed / delete the selected measurement"},
        {"Ctrl+Z / Ctrl+Shift+Z, Ctrl+Y", "undo / redo the last measurement edit (measuring) or landmark edit"},
        {"Alt + arrows, Page Up/Down", "move the selected modality 0.1 mm along L, P, S (Shift: rotate 0.1 degree)"},
        {"S", "screenshot of the view at its size on screen (new file name, with JSON sidecar)"},
        {"Ctrl+S", "save the session (scene file)"},
        {"M", "export a movie with the Export panel's settings"},
        {"A", "annotations on / off (view, screenshots, movies)"},
        {"E / Shift+E", "mark the frame shown as end-diastole / end-systole"},
        {"Tab", "hide / show the panels (the view takes the window)"},
        {"H / F1", "this help"},
        {"Esc", "cancel an export, drop the measurement being placed, leave measuring or landmark mode, or quit"},
    };
    return list;
}

}  // namespace phasecast::app
