// Everything the viewer holds between frames: the scene and its clock, GPU resources, input,
// panel state, a movie export or a scene load in progress, landmarks being placed, the script.
// Shared by the files of apps/viewer/ (input, actions, panels); not part of any public API.
#pragma once

#include <functional>

#include "MovieExport.h"
#include "viewer/Landmarking.h"
#include "viewer/SceneLoader.h"
#include "viewer/Script.h"
#include "viewer/Viewer.h"

#include "fusion/PhaseClock.h"
#include "fusion/Scene.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace phasecast::app {

// A message shown in the status bar (and printed): what was saved, or what went wrong.
struct StatusLine {
    std::string text;
    bool error = false;
};

// Text fields of the export and session panels.
struct ExportForm {
    char screenshotFile[512] = "screenshot.png";
    bool windowSize = true;
    int size[2] = {1920, 1080};
    char movieFile[512] = "movie.mp4";
    float cycles = 1.0f;
    float fps = 25.0f;
    int movieSize[2] = {640, 480};
    char sessionFile[512] = "session.json";
    char openFile[512] = "";
    char itkFile[512] = "registration.tfm";
    bool overwrite = false;
};

struct ViewerState {
    fusion::Scene scene;
    fusion::Camera home;
    ViewerOptions options;
    fusion::PhaseClock clock;
    std::filesystem::path scenePath;  // where the scene came from (empty: not from a file)
    bool sceneReady = false;

    GLFWwindow* window = nullptr;
    std::unique_ptr<render::GpuScene> gpu;
    std::unique_ptr<render::RayCaster> caster;

    // Input
    double lastX = 0, lastY = 0;
    int dragButton = -1;
    bool dragMovesClipPlane = false;

    // Panels
    bool showUi = true;
    bool showHelp = false;
    std::size_t selected = 0;  // modality (volumes first, then planes)
    std::size_t selectedPoint = 0;  // control point of the selected volume's transfer function
    float nudgeMm = 1.0f, nudgeDegrees = 1.0f;
    bool nudgeAllPhases = true;
    double frameMs = 0;  // smoothed wall time per frame
    StatusLine status;
    ExportForm form;
    std::map<const fusion::VolumeSequence*, std::vector<float>> histograms;  // log counts, cached

    // Jobs spanning frames
    std::unique_ptr<MovieExport> movie;
    std::unique_ptr<SceneLoader> loader;
    Landmarking landmarks;
    std::unique_ptr<ScriptRunner> script;
    std::filesystem::path pendingGrab;  // the window with its panels, after this frame
    io::Overwrite pendingGrabOverwrite = io::Overwrite::No;
    std::string openPanel;              // a panel the script asked to open
    int framesDrawn = 0;
    bool quit = false;
    int exitCode = 0;

    fusion::SceneFrame currentFrame() const { return fusion::frameAt(scene, clock.phase()); }
    ivec2 framebufferSize() const;
    void report(std::string text, bool error = false);
};

// Runs a panel's action; a refusal or failure (io::InputError, ...) is reported in the window
// instead of ending it.
void guarded(ViewerState& s, const std::function<void()>& action);

// Actions shared by the keys, the panels and the script (ViewerActions.cpp). Those that
// write files throw io::OutputError when refused or failed; callers report it.
void adoptScene(ViewerState& s, fusion::Scene scene, std::filesystem::path path);
void stepPhase(ViewerState& s, int direction);
void scrubPhase(ViewerState& s, double phase);  // pauses
void applyStandardView(ViewerState& s, fusion::AnatomicalView view);
void setPlaybackFromClock(ViewerState& s);  // scene.playback <- clock (before saving)
void saveSession(ViewerState& s, const std::filesystem::path& file, io::Overwrite overwrite);
// PNG at `size` (the framebuffer's when zero) plus FILE.json: a scene file that reproduces it.
void saveScreenshot(ViewerState& s, const std::filesystem::path& file, ivec2 size, io::Overwrite overwrite);
void startMovie(ViewerState& s, const MovieRequest& request);
// Moves/rotates modality `m` in the reference world: translation in mm along the LPS axes,
// rotation in degrees about the LPS axes through the modality's centre; for every phase or only
// for the reference frame nearest the current phase.
void nudgeRegistration(ViewerState& s, std::size_t m, const dvec3& translationMm, const dvec3& rotationDegrees,
                       bool allPhases);
// The modality's registration at the current phase as an ITK transform file (movingFromFixed).
void saveRegistrationItk(ViewerState& s, std::size_t m, const std::filesystem::path& file, io::Overwrite overwrite);
void moveClipPlane(ViewerState& s, double mm);
// Places half a landmark pair at framebuffer pixel (x, y), rows top-down: on the reference
// volume (its first opaque hit), or on the landmark modality (its plane or its first opaque hit)
// completing the pending pair. False, with the reason in s.status, when the ray hits nothing.
bool pickLandmark(ViewerState& s, bool reference, dvec2 pixel);

// Input (Input.cpp) and panels (ViewerUi*.cpp).
void installInputCallbacks(ViewerState& s);
void drawPanels(ViewerState& s);
void drawLoadingPanel(ViewerState& s);
void drawOrientationMarker(ViewerState& s);
void drawModalitiesPanel(ViewerState& s);
void drawTransferFunctionEditor(ViewerState& s, std::size_t volumeLayer);
void drawPlaybackPanel(ViewerState& s);
void drawCameraPanel(ViewerState& s);
void drawRegistrationPanel(ViewerState& s);
void drawExportPanel(ViewerState& s);
void drawHelpPanel(ViewerState& s);

// The keyboard shortcuts, for the help panel and docs/USER_GUIDE.md.
struct Shortcut {
    const char* keys;
    const char* action;
};
const std::vector<Shortcut>& shortcuts();

}  // namespace phasecast::app
