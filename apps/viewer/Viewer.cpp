#include "viewer/Viewer.h"

#include "fusion/SceneFrame.h"
#include "io/PngWriter.h"
#include "render/GlContext.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

namespace phasecast::app {

struct Viewer::State {
    fusion::Scene scene;
    fusion::Camera home;
    ViewerOptions options;
    fusion::PhaseClock clock;
    GLFWwindow* window = nullptr;
    std::unique_ptr<render::GpuScene> gpu;
    std::unique_ptr<render::RayCaster> caster;
    double lastX = 0, lastY = 0;
    int dragButton = -1;
    bool screenshotRequested = false;
    double frameMs = 0;

    void onKey(int key, int action, int mods);
    void onMouseButton(int button, int action);
    void onCursor(double x, double y);
    void onScroll(double dy) { scene.camera.zoom(std::pow(1.1, dy)); }
    void screenshot(const std::filesystem::path& file, io::Overwrite overwrite);
    ivec2 framebufferSize() const {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        return {std::max(w, 1), std::max(h, 1)};
    }
};

namespace {
Viewer::State* stateOf(GLFWwindow* w) { return static_cast<Viewer::State*>(glfwGetWindowUserPointer(w)); }

std::filesystem::path uniqueScreenshotName() {
    const std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    std::filesystem::path p = std::string("phasecast-") + stamp + ".png";
    for (int i = 2; std::filesystem::exists(p); ++i) p = std::string("phasecast-") + stamp + "-" + std::to_string(i) + ".png";
    return p;
}
}  // namespace

void Viewer::State::onKey(int key, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    const int phases = int(scene.referenceFrameCount());
    switch (key) {
    case GLFW_KEY_SPACE: clock.toggle(); break;
    case GLFW_KEY_RIGHT: clock.pause(); clock.step(+1, phases); break;
    case GLFW_KEY_LEFT: clock.pause(); clock.step(-1, phases); break;
    case GLFW_KEY_S: screenshotRequested = true; break;
    case GLFW_KEY_R: scene.camera = home; break;
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); break;
    default: break;
    }
}

void Viewer::State::onMouseButton(int button, int action) {
    if (action == GLFW_PRESS) {
        dragButton = button;
        glfwGetCursorPos(window, &lastX, &lastY);
    } else if (button == dragButton) {
        dragButton = -1;
    }
}

void Viewer::State::onCursor(double x, double y) {
    const double dx = x - lastX, dy = y - lastY;
    lastX = x;
    lastY = y;
    int w = 0, h = 0;
    glfwGetWindowSize(window, &w, &h);
    if (dragButton == GLFW_MOUSE_BUTTON_LEFT) scene.camera.orbit(dx * 0.4, -dy * 0.4);
    else if (dragButton == GLFW_MOUSE_BUTTON_RIGHT) scene.camera.zoom(std::pow(1.005, -dy));
    else if (dragButton == GLFW_MOUSE_BUTTON_MIDDLE) scene.camera.pan(dx / std::max(h, 1), dy / std::max(h, 1));
}

void Viewer::State::screenshot(const std::filesystem::path& file, io::Overwrite overwrite) {
    // Rendered offscreen by the same ray caster at the framebuffer's size: not a stretched grab.
    const fusion::RgbaImage image = caster->render(scene, fusion::frameAt(scene, clock.phase()), *gpu, framebufferSize());
    io::writePng(image, file, overwrite);
    std::printf("screenshot: %s\n", file.string().c_str());
}

Viewer::Viewer(fusion::Scene scene, ViewerOptions options) : state_(std::make_unique<State>()) {
    state_->scene = std::move(scene);
    state_->home = state_->scene.camera;
    state_->options = std::move(options);
    state_->clock.setHeartRate(state_->scene.playback.bpm);
    if (!state_->scene.playback.rPeaks.empty()) state_->clock.setRPeaks(state_->scene.playback.rPeaks);
    state_->clock.setSpeed(state_->scene.playback.speed);
    state_->clock.setLoop(state_->scene.playback.loop);
    state_->clock.scrub(state_->scene.playback.phase);
    if (state_->scene.playback.playing) state_->clock.play();
}

Viewer::~Viewer() {
    if (state_->window) {
        state_->caster.reset();
        state_->gpu.reset();
        glfwDestroyWindow(state_->window);
        glfwTerminate();
    }
}

bool displayAvailable() {
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return false;
    if (!glfwInit()) return false;
    glfwTerminate();
    return true;
}

int Viewer::run() {
    State& s = *state_;
    glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "GLFW error %d: %s\n", code, text); });
    if (!glfwInit()) throw render::ContextError("cannot open a window: GLFW found no display (set DISPLAY, or use `phasecast render`)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    s.window = glfwCreateWindow(s.options.size.x, s.options.size.y, s.options.title.c_str(), nullptr, nullptr);
    if (!s.window) {
        glfwTerminate();
        throw render::ContextError("cannot open an OpenGL 4.5 core window");
    }
    glfwMakeContextCurrent(s.window);
    glfwSwapInterval(s.options.capture.empty() ? 1 : 0);
    render::requireGl45();
    glfwSetWindowUserPointer(s.window, &s);
    glfwSetKeyCallback(s.window, [](GLFWwindow* w, int k, int, int a, int m) { stateOf(w)->onKey(k, a, m); });
    glfwSetMouseButtonCallback(s.window, [](GLFWwindow* w, int b, int a, int) { stateOf(w)->onMouseButton(b, a); });
    glfwSetCursorPosCallback(s.window, [](GLFWwindow* w, double x, double y) { stateOf(w)->onCursor(x, y); });
    glfwSetScrollCallback(s.window, [](GLFWwindow* w, double, double dy) { stateOf(w)->onScroll(dy); });

    s.gpu = std::make_unique<render::GpuScene>();
    s.gpu->sync(s.scene);
    s.caster = std::make_unique<render::RayCaster>();

    auto last = std::chrono::steady_clock::now();
    int frames = 0;
    while (!glfwWindowShouldClose(s.window)) {
        glfwPollEvents();
        const auto now = std::chrono::steady_clock::now();
        const double dt = std::chrono::duration<double>(now - last).count();
        last = now;
        s.frameMs = 0.9 * s.frameMs + 0.1 * dt * 1000.0;
        s.clock.advance(dt);
        const ivec2 fb = s.framebufferSize();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fb.x, fb.y);
        const fusion::SceneFrame frame = fusion::frameAt(s.scene, s.clock.phase());
        s.caster->draw(s.scene, frame, *s.gpu, fb);
        if (s.screenshotRequested) {
            s.screenshotRequested = false;
            s.screenshot(uniqueScreenshotName(), io::Overwrite::No);
        }
        glfwSwapBuffers(s.window);
        char title[160];
        std::snprintf(title, sizeof title, "%s  phase %.2f  frame %zu/%zu  %.1f ms  %s", s.options.title.c_str(),
                      s.clock.phase(), frame.volumes.empty() ? 0 : frame.volumes[0].frames.a + 1,
                      s.scene.referenceFrameCount(), s.frameMs, s.clock.playing() ? "" : "(paused)");
        glfwSetWindowTitle(s.window, title);
        if (!s.options.capture.empty() && ++frames >= s.options.afterFrames) {
            s.screenshot(s.options.capture, io::Overwrite::Yes);
            break;
        }
    }
    return 0;
}

}  // namespace phasecast::app
