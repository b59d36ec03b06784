// The interactive viewer: a GLFW window drawing the scene with the same ray caster as
// `render`, playing it in step with the phase clock. Mouse: left-drag orbit, right-drag or
// wheel zoom, middle-drag pan. Keys: space play/pause, left/right step a phase, S screenshot,
// R reset the camera, Esc quit. With a capture file it renders N frames, writes the capture
// (offscreen, at the window's size) and quits: that is how tests drive it.
#pragma once

#include "fusion/PhaseClock.h"
#include "fusion/Scene.h"

#include <filesystem>
#include <memory>

namespace phasecast::app {

struct ViewerOptions {
    ivec2 size{1280, 800};
    std::filesystem::path capture;  // empty = interactive
    int afterFrames = 0;
    std::string title = "phasecast";
};

class Viewer {
public:
    Viewer(fusion::Scene scene, ViewerOptions options);
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;
    // Opens the window and runs until closed; throws render::ContextError without a display.
    int run();

    struct State;  // window, GPU resources, clock, input state (Viewer.cpp)

private:
    std::unique_ptr<State> state_;
};

// True when a window can be opened (an X11 or Wayland display is set and GLFW starts).
bool displayAvailable();

}  // namespace phasecast::app
