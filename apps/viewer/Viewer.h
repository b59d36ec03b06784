// The interactive viewer: a GLFW window drawing the scene with the same ray caster as `render`,
// played in step with the phase clock, under a Dear ImGui interface (modalities, transfer
// functions, playback timeline, camera, clip plane and crop box, registration and landmarks,
// export). docs/USER_GUIDE.md describes it; shortcuts() lists the keys.
//
// The panels dock beside the view (a side panel on the left, a status bar below) and never
// cover it: the 3D view is marched into the rest of the window, annotations on top.
//
// For tests and batch jobs: a capture file writes the view (rendered offscreen at the window's
// size with its annotations: what `phasecast render` writes, never the interface) once the script has run and N
// frames are drawn, then quits; a script (Script.h) drives the same actions as the panels.
#pragma once

#include "fusion/Scene.h"
#include "io/Progress.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace phasecast::app {

struct ViewerOptions {
    ivec2 size{1280, 800};
    std::filesystem::path capture;  // empty = interactive
    bool overwriteCapture = false;  // replace an existing capture file (--overwrite)
    int afterFrames = 1;
    std::string script;             // scripted actions (Script.h); empty = none
    std::string title = "phasecast";
    std::size_t gpuBudgetBytes = 0;  // 0: what the driver reports free
    bool annotations = true;        // burnt into the view, screenshots and movies (key A)
    std::filesystem::path record;   // live streams recorded as a PLUS sequence (view --record)
    bool overwriteRecord = false;
};

struct ViewerState;

class Viewer {
public:
    // Reads the scene on a worker thread once the window is open, showing progress.
    Viewer(std::function<fusion::Scene(const io::Progress&)> load, std::filesystem::path path, ViewerOptions options);
    Viewer(fusion::Scene scene, ViewerOptions options);
    // Opens `file` as `load` would with loadScene(), progressively where it can (a lone NIfTI:
    // phase 0 is shown while the other frames are read); `adjust` (may be empty) applies to the
    // scene first.
    Viewer(std::filesystem::path file, std::function<fusion::Scene(fusion::Scene)> adjust, ViewerOptions options);
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;
    // Opens the window and runs until closed. Returns the exit code: 0, or 2/3/5 when a script
    // command was malformed or refused (a bad scene in a scripted or capture run is 3; an
    // output that could not be written, 5).
    // Throws render::ContextError without a display; UsageError for a malformed script.
    int run();

private:
    std::unique_ptr<ViewerState> state_;
    struct PendingLoad {
        std::function<fusion::Scene(const io::Progress&)> load;
        std::filesystem::path path;
        bool openFile = false;  // through SceneLoader::open(path, adjust)
        std::function<fusion::Scene(fusion::Scene)> adjust;
    } pendingLoad_;
};

// True when a window can be opened (an X11 or Wayland display is set and GLFW starts).
bool displayAvailable();

}  // namespace phasecast::app
