#include "viewer/Viewer.h"

#include "viewer/LiveStreams.h"
#include "viewer/ViewerState.h"

#include "ExitCode.h"
#include "Options.h"
#include "render/SceneFit.h"
#include "io/InputError.h"
#include "io/UserCalibration.h"
#include "io/output/OutputError.h"
#include "io/video/PngWriter.h"
#include "render/GlContext.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace phasecast::app {

namespace {

// One frame with only the interface: while reading and uploading, the window keeps drawing.
void drawInterfaceOnly(ViewerState& s, const std::function<void()>& panels) {
    glfwPollEvents();
    const ivec2 fb = s.framebufferSize();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb.x, fb.y);
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    panels();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(s.window);
}

// Uploads what the scene holds to the GPU, drawing progress between frames.
void upload(ViewerState& s) {
    render::checkSceneFitsGpu(s.scene);  // a texture that does not fit: exit 4 with the sizes
    std::size_t shown = 0;
    s.gpu->sync(s.scene, [&](std::size_t done, std::size_t total) {
        if (s.options.capture.empty() && (done == total || done - shown >= std::max<std::size_t>(1, total / 50))) {
            shown = done;
            drawInterfaceOnly(s, [&] {
                ImGui::SetNextWindowPos(ImVec2(20, 20));
                ImGui::Begin("Loading", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
                ImGui::Text("uploading to the GPU: %zu of %zu frames", done, total);
                ImGui::ProgressBar(float(done) / float(std::max<std::size_t>(total, 1)), ImVec2(360, 0));
                ImGui::End();
            });
        }
    });
}

// While a progressive open still reads: how many frames are in, over the view.
void drawArrivingProgress(const ViewerState& s) {
    const std::size_t in = s.arriving->joined(), total = s.arriving->total();
    ImGui::SetNextWindowPos(ImVec2(20, 20), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.6f);
    ImGui::Begin("##reading", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs);
    ImGui::Text("reading frames: %zu of %zu (frames not in yet are drawn from the nearest)", in, total);
    ImGui::ProgressBar(float(in) / float(std::max<std::size_t>(total, 1)), ImVec2(360, 0));
    ImGui::End();
}

bool scripted(const ViewerState& s) { return !s.options.capture.empty() || !s.options.script.empty(); }

// Polls the worker reading a scene; true once a scene is ready to draw.
bool pollLoader(ViewerState& s) {
    if (!s.loader) return s.sceneReady;
    if (!s.loader->finished()) {
        drawInterfaceOnly(s, [&] { drawLoadingPanel(s); });
        return false;
    }
    std::optional<fusion::Scene> scene = s.loader->takeScene();
    const std::filesystem::path path = s.loader->path();
    const std::string error = s.loader->error();
    if (!scene) {
        s.loader.reset();
        s.report(error, true);
        if (scripted(s) || !s.sceneReady) {
            if (scripted(s)) {
                s.exitCode = toInt(ExitCode::BadInput);
                s.quit = true;
            }
        }
        return s.sceneReady;
    }
    std::unique_ptr<ProgressiveLoad> arriving = s.loader->takeArriving();
    s.loader.reset();
    s.arriving.reset();  // a load of the scene before this one stops here
    adoptScene(s, std::move(*scene), path);
    // Phase 0 is shown while the other frames arrive, resident or streamed (a sequence over the
    // GPU budget streams the frames that are in). A scripted or capture run draws meanwhile too;
    // its commands and its capture wait for them (ViewerState::finishArrivingFrames), so that
    // their pictures are never a substitute.
    upload(s);
    s.report("opened " + (path.empty() ? std::string("the demo") : path.string()) +
             (arriving && !arriving->complete() ? ": phase 0 shown, reading the other " + std::to_string(arriving->total() - arriving->joined()) + " frames"
                                                : std::string()));
    if (arriving && !arriving->complete()) s.arriving = std::move(arriving);
    for (const std::string& warning : io::pixelScaleWarnings(s.scene)) s.report(warning, true);
    return true;
}

void drawMovieStep(ViewerState& s) {
    if (!s.movie) return;
    try {
        if (!s.movie->step(*s.caster, *s.gpu)) {
            const std::size_t frames = s.movie->frameCount();
            const bool png = s.movie->isPngSequence();
            const std::filesystem::path written = s.movie->finish();
            s.movie.reset();
            s.report("movie: " + std::to_string(frames) + " frames to " + written.string() +
                     (png ? " (PNG frames: no movie codec opened)" : ""));
        }
    } catch (const std::exception& e) {
        s.movie.reset();
        s.report(std::string("movie export failed: ") + e.what(), true);
        if (scripted(s))
            s.exitCode = toInt(dynamic_cast<const io::OutputError*>(&e) ? ExitCode::Output : ExitCode::BadInput), s.quit = true;
    }
}

// The 3D view in its docked rectangle (the rest of the window is the panels'), annotated, then
// blitted to the window.
void drawViewDocked(ViewerState& s) {
    const ivec2 fb = s.framebufferSize();
    s.viewRect = s.dockedViewRect(fb);
    if (!s.windowTarget || s.windowTarget->width() != fb.x || s.windowTarget->height() != fb.y)
        s.windowTarget = std::make_unique<render::gl::Framebuffer>(fb.x, fb.y);
    const float background[4] = {0.08f, 0.08f, 0.1f, 1.0f};
    glClearNamedFramebufferfv(s.windowTarget->id(), GL_COLOR, 0, background);
    const fusion::SceneFrame frame = s.currentFrame();
    showLandmarks(s);  // the markers draw the pairs as edited now
    showMeasuring(s);  // and the measurement being placed, following the mouse
    // Streamed sequences fill their ring ahead of the clock; never waits.
    s.gpu->prefetch(s.scene, frame, s.scene.playback.speed < 0 ? -1 : 1);
    s.views = s.view->draw(*s.caster, s.scene, frame, *s.gpu, *s.windowTarget, s.viewRect, glfwGetTime());
    s.windowTarget->blitTo(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb.x, fb.y);
}

// Scripted runs say when a panel's text does not fit (the tests read it).
void reportCutOffText(const ViewerState& s) {
    for (const std::string& line : textCutOff()) std::printf("text cut off: %s\n", line.c_str());
    std::fflush(stdout);
}

// The back buffer as drawn, panels included: pictures of the interface for the user guide.
void grabWindow(ViewerState& s) {
    const ivec2 fb = s.framebufferSize();
    fusion::RgbaImage image(fb.x, fb.y);
    std::vector<std::uint8_t> rows(image.pixels.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, fb.x, fb.y, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    for (int y = 0; y < fb.y; ++y)  // OpenGL rows run bottom-up
        std::copy_n(rows.data() + std::size_t(fb.y - 1 - y) * fb.x * 4, std::size_t(fb.x) * 4, image.at(0, y));
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
    try {
        io::writePng(image, s.pendingGrab, s.pendingGrabOverwrite);
        reportCutOffText(s);
        const render::ViewRect r = s.viewRect;
        char view[96];  // where the view is in the grab, rows top-down (tests crop it)
        std::snprintf(view, sizeof view, " (view at %d,%d size %dx%d)", r.origin.x, fb.y - r.origin.y - r.size.y, r.size.x, r.size.y);
        s.report("grab: " + s.pendingGrab.string() + view);
    } catch (const io::OutputError& e) {
        s.report(e.what(), true);
        if (scripted(s)) s.exitCode = toInt(ExitCode::Output), s.quit = true;
    }
    s.pendingGrab.clear();
}

}  // namespace

Viewer::Viewer(std::function<fusion::Scene(const io::Progress&)> load, std::filesystem::path path, ViewerOptions options)
    : state_(std::make_unique<ViewerState>()) {
    state_->options = std::move(options);
    if (!state_->options.script.empty()) state_->script = std::make_unique<ScriptRunner>(parseScript(state_->options.script));
    state_->scenePath = path;
    // Started by run(), once the window is open (so that the window shows the progress).
    pendingLoad_ = {std::move(load), std::move(path)};
}

Viewer::Viewer(std::filesystem::path file, std::function<fusion::Scene(fusion::Scene)> adjust, ViewerOptions options)
    : state_(std::make_unique<ViewerState>()) {
    state_->options = std::move(options);
    if (!state_->options.script.empty()) state_->script = std::make_unique<ScriptRunner>(parseScript(state_->options.script));
    state_->scenePath = file;
    pendingLoad_.path = std::move(file);
    pendingLoad_.openFile = true;
    pendingLoad_.adjust = std::move(adjust);
}

Viewer::Viewer(fusion::Scene scene, ViewerOptions options) : state_(std::make_unique<ViewerState>()) {
    state_->options = std::move(options);
    if (!state_->options.script.empty()) state_->script = std::make_unique<ScriptRunner>(parseScript(state_->options.script));
    adoptScene(*state_, std::move(scene), {});
}

Viewer::~Viewer() {
    ViewerState& s = *state_;
    s.loader.reset();
    if (s.window) {
        s.movie.reset();
        s.gpu->setLivePlanes({});
        s.live.reset();  // its textures, before the context goes
        s.view.reset();
        s.windowTarget.reset();
        s.caster.reset();
        s.gpu.reset();
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        glfwDestroyWindow(s.window);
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
    ViewerState& s = *state_;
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
    glfwSwapInterval(scripted(s) ? 0 : 1);
    render::requireGl45();

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    installInputCallbacks(s);  // before ImGui's, which chain to them
    ImGui_ImplGlfw_InitForOpenGL(s.window, true);
    ImGui_ImplOpenGL3_Init("#version 450 core");

    s.gpu = std::make_unique<render::GpuScene>(s.options.gpuBudgetBytes);
    s.caster = std::make_unique<render::LayoutRenderer>();
    s.view = std::make_unique<annotations::AnnotatedView>(s.options.annotations);
    if (pendingLoad_.openFile) s.loader = SceneLoader::open(pendingLoad_.path, std::move(pendingLoad_.adjust));
    else if (pendingLoad_.load) s.loader = std::make_unique<SceneLoader>(std::move(pendingLoad_.load), pendingLoad_.path);
    else upload(s);

    auto last = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(s.window) && !s.quit) {
        const bool wasLoading = bool(s.loader) || s.framesDrawn == 0;
        if (!pollLoader(s)) {
            if (!s.loader && !s.sceneReady && !s.quit)  // the first scene failed: show why, offer another
                drawInterfaceOnly(s, [&] { drawLoadingPanel(s); });
            continue;
        }
        glfwPollEvents();
        if (wasLoading) last = std::chrono::steady_clock::now();  // reading and uploading is no heart time
        const auto now = std::chrono::steady_clock::now();
        const double dt = std::chrono::duration<double>(now - last).count();
        last = now;
        s.frameMs = s.frameMs == 0 ? dt * 1000.0 : 0.9 * s.frameMs + 0.1 * dt * 1000.0;
        if (s.script) {
            try {
                s.script->step(s);
            } catch (const std::exception& e) {
                // A failed action ends a scripted run with the command's exit code for it.
                s.report(e.what(), true);
                return toInt(failureOf(e).code);
            }
            if (s.quit) break;
            if (s.loader) continue;
        }
        if (!s.movie) s.clock.advance(dt);
        updateLiveStreams(s);  // after the clock: a live frame sets the phase it shows
        s.deliverArrivingFrames();
        s.gpu->sync(s.scene);

        drawViewDocked(s);
        drawMovieStep(s);
        ++s.framesDrawn;

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        if (s.showUi) drawPanels(s);
        drawAdjustmentHandles(s);
        if (s.arriving) {
            drawArrivingProgress(s);
            ++s.arrivingProgressDrawn;
        }
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!s.pendingGrab.empty()) grabWindow(s);

        if (!s.options.capture.empty() && (!s.script || s.script->done()) && !s.movie &&
            s.framesDrawn >= s.options.afterFrames) {
            // Offscreen at the window's size, without the interface: what `render` writes.
            s.finishArrivingFrames();
            const ivec2 fb = s.framebufferSize();
            reportCutOffText(s);
            io::writePng(s.renderView(fb), s.options.capture,
                         s.options.overwriteCapture ? io::Overwrite::Yes : io::Overwrite::No);
            std::printf("capture: %s (%dx%d, phase %.4f)\n", s.options.capture.string().c_str(), fb.x, fb.y, s.clock.phase());
            break;
        }
        glfwSwapBuffers(s.window);
        liveFramePresented(s);
        // A streamed reference sequence whose frame is still on its way: say which one is shown.
        std::string streaming;
        const fusion::SceneFrame frame = s.currentFrame();
        if (!s.scene.volumes.empty() && !frame.volumes.empty() && s.gpu->streamed(s.scene.volumes[0])) {
            const render::FrameView shown = s.gpu->volumeFrame(s.scene.volumes[0], frame.volumes[0].frames.a);
            streaming = shown.substituted() ? "  (streaming: frame " + std::to_string(shown.frame) + " shown for " +
                                                  std::to_string(shown.requested) + ")"
                                            : "  (streaming)";
        }
        char title[240];
        std::snprintf(title, sizeof title, "%s  phase %.2f  %.1f ms%s%s", s.options.title.c_str(), s.clock.phase(), s.frameMs,
                      s.clock.playing() ? "" : "  (paused)", streaming.c_str());
        glfwSetWindowTitle(s.window, title);
    }
    return s.exitCode;
}

}  // namespace phasecast::app
