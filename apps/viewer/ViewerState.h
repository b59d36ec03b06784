// Everything the viewer holds between frames: the scene and its clock, GPU resources, input,
// panel state, a movie export or a scene load in progress, landmarks being placed, the script.
// Shared by the files of apps/viewer/ (input, actions, panels); not part of any public API.
#pragma once

#include <functional>

#include "MovieExport.h"
#include "annotations/AnnotatedView.h"
#include "viewer/Landmarking.h"
#include "viewer/MeasuringTool.h"
#include "viewer/Adjustment.h"
#include "fusion/registration/IntensityRegistration.h"
#include "viewer/SceneLoader.h"
#include "viewer/Script.h"
#include "viewer/Viewer.h"

#include "fusion/PhaseClock.h"
#include "fusion/Scene.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"
#include "render/ViewRect.h"
#include "render/gl/Framebuffer.h"
#include "render/LayoutRenderer.h"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace phasecast::app {

struct LiveSession;  // viewer/LiveStreams.h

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
    bool framePerPhase = true;  // one movie frame per acquired phase (MovieRequest::fps 0), not fps
    bool movieViewSize = true;  // the movie at the view's size, not movieSize
    int movieSize[2] = {640, 480};
    char sessionFile[512] = "session.json";
    char openFile[512] = "";
    char itkFile[512] = "registration.tfm";
    char transferFunctionFile[512] = "transfer-function.json";
    bool overwrite = false;
};

// The mouse between its events: where it was, and what a drag under way moves.
struct PointerState {
    double lastX = 0, lastY = 0;
    double pressX = 0, pressY = 0;  // where the left button went down (a click or a drag?)
    int dragButton = -1;
    bool dragMovesClipPlane = false;
    int cursorDragSlot = -1;  // a left drag in a slice view moves the cursor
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
    // The layout renderer (3D views through its ray caster, slice views through the reslice
    // pass), drawn through the annotated view, and where the last frame placed each view (window
    // framebuffer pixels; for clicks and scrolling).
    std::unique_ptr<render::LayoutRenderer> caster;
    std::unique_ptr<annotations::AnnotatedView> view;    // layout + annotations, for every picture
    std::unique_ptr<render::gl::Framebuffer> windowTarget;  // the window's picture before the blit
    std::unique_ptr<render::gl::Framebuffer> captureTarget; // placing views as a capture shows them
    std::vector<render::PlacedView> views;

    // Docking: the side panel and the status bar take their strips, the views the rest
    // (framebuffer pixels, GL convention: origin at the lower left).
    render::ViewRect viewRect;
    float statusHeight = 30;  // measured from the wrapped status text, one frame late

    PointerState pointer;  // the mouse between its events (Input.cpp)

    // Panels
    bool showUi = true;
    bool showHelp = false;
    bool scrollToHelp = false;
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
    // A progressive open still reading frames (phase 0 is shown meanwhile); empty once all are in.
    std::unique_ptr<ProgressiveLoad> arriving;
    int arrivingProgressDrawn = 0;  // frames drawn with its progress shown (the script's `stats`)
    Landmarking landmarks;
    MeasuringTool measuring;  // distances and angles placed by clicks (MeasuringTool.h)
    Adjustment adjust;  // drags of the modality and the fan, the user's calibration (Adjustment.h)
    std::unique_ptr<ScriptRunner> script;
    std::shared_ptr<LiveSession> live;  // the scene's igtl:// planes (LiveStreams.h); null without one
    std::filesystem::path pendingGrab;  // the window with its panels, after this frame
    io::Overwrite pendingGrabOverwrite = io::Overwrite::No;
    std::string openPanel;              // a panel the script asked to open
    int framesDrawn = 0;
    bool quit = false;
    int exitCode = 0;

    fusion::SceneFrame currentFrame() const { return fusion::frameAt(scene, clock.phase()); }
    ivec2 framebufferSize() const;
    // Where the view goes in a framebuffer of this size, given which panels are shown.
    render::ViewRect dockedViewRect(ivec2 framebuffer) const;
    int sidePanelWidth(ivec2 framebuffer) const;
    // The 3D view offscreen at `size` with annotations (when on): captures, screenshots. Waits
    // for a streamed sequence's frames of this phase. Refuses (io::InputError) a phase whose
    // frame the file did not give (VolumeSequence::missingFrames).
    fusion::RgbaImage renderView(ivec2 size);
    void report(std::string text, bool error = false);
    // The frames of a progressive open that have come since join the scene (the next sync
    // uploads them); once all are in, says so and drops the load. A read that failed is
    // reported and ends the load.
    void deliverArrivingFrames();
    // Waits for every frame still arriving and uploads them: what a capture, an export or a
    // script command needs (their pictures are of the phase asked for, never a substitute).
    // A read that fails leaves the frames read in the scene, the others marked missing.
    void finishArrivingFrames();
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
// PNG at `size` (the docked view's when zero) plus FILE.json: a scene file that reproduces it.
void saveScreenshot(ViewerState& s, const std::filesystem::path& file, ivec2 size, io::Overwrite overwrite);
void startMovie(ViewerState& s, const MovieRequest& request);
// The view's size as a movie takes it (even: the MP4 codec's blocks), before the first frame the
// window's.
ivec2 movieSizeOfView(const ViewerState& s);
// What key `key` (GLFW_KEY_*) with `mods` does in the window: the script's `key` command.
void pressKey(ViewerState& s, int key, int mods);
// Moves/rotates modality `m` in the reference world: translation in mm along the LPS axes,
// rotation in degrees about the LPS axes through the modality's centre; for every phase or only
// for the reference frame nearest the current phase.
void nudgeRegistration(ViewerState& s, std::size_t m, const dvec3& translationMm, const dvec3& rotationDegrees,
                       bool allPhases);
// The modality's registration at the current phase as an ITK transform file (movingFromFixed).
void saveRegistrationItk(ViewerState& s, std::size_t m, const std::filesystem::path& file, io::Overwrite overwrite);
void moveClipPlane(ViewerState& s, double mm);
// The review workspace (ViewLinking.cpp): a click at framebuffer pixel (x, y), rows top-down, in
// a slice view moves the world cursor there; scrolling there steps the slice. Both return
// false, doing nothing, when the pixel is not in a slice view.
bool clickSliceView(ViewerState& s, dvec2 pixel);
// Places the views as a capture shows them (the layout over the whole window, not docked), so
// that script commands address the pixels of the pictures they capture.
void placeViewsAsCaptured(ViewerState& s);
bool scrollSliceView(ViewerState& s, dvec2 pixel, int steps);
// A click (press and release without a drag) in a 3D view of a layout with slice views moves
// the cursor to the reference volume's first opaque point under it (fusion::pickVolume).
bool clickThreeDView(ViewerState& s, dvec2 pixel);
void setLayout(ViewerState& s, fusion::LayoutKind layout);
// The 3D view under framebuffer pixel `pixel`: its size and the pixel in it. Before the first
// frame placed any view, the whole framebuffer counts as one 3D view.
bool threeDViewAt(const ViewerState& s, dvec2 pixel, ivec2& size, dvec2& local);
// Places half a landmark pair at framebuffer pixel (x, y), rows top-down (LandmarkPlacing.cpp):
// on the reference volume, or on the landmark modality completing the pending pair. In a 3D view
// the first opaque hit of the volume (or where the ray meets the plane); in a slice or plane
// view the exact point under the pixel on the view's plane (a plane modality's point in its own
// plane view). False, with the reason in s.status, when nothing is hit or the point is outside
// the modality. `pixel` is in a picture of `pictureSize` where s.views placed the views (the
// window, or a capture at window size for scripts).
bool pickLandmark(ViewerState& s, bool reference, dvec2 pixel, ivec2 pictureSize);
// Adds the landmark pairs of a file (an MNI .tag, a pairs text, or the MR's Slicer .mrk.json
// with `moving` the modality's) to the landmark modality's, at the reference frame shown
// (LandmarkFiles.cpp). Throws io::InputError for a bad file.
void loadLandmarkFile(ViewerState& s, const std::filesystem::path& file, const std::filesystem::path& moving = {});
// Undoes (or redoes) the last landmark edit, saying what in the status line.
void undoLandmarkEdit(ViewerState& s, bool redo);
// Before a picture is drawn: the pairs as edited now into scene.landmarks (the annotation layer
// draws those), and the pending reference point as the next pair's marker.
void showLandmarks(ViewerState& s);
// End-diastole / end-systole at the reference frame shown now (the user's, over the data's).
void markCardiacEvent(ViewerState& s, fusion::CardiacEvent event);
void clearCardiacEvents(ViewerState& s);
// Panels whose text does not fit their width (or, without a scroll bar, their height) in the
// last frame: "status bar: needs 812 px, has 640". Capture and grab runs print them.
std::vector<std::string> textCutOff();
// Adds the modality in `file` to the open scene (a 2D(+t) file as a plane with its fan detected,
// else a volume); RegistrationActions.cpp.
void addModality(ViewerState& s, const std::filesystem::path& file);
// `phasecast register` on modality m: every phase, from its current pose, applied.
void registerModality(ViewerState& s, std::size_t m, fusion::RegistrationMetric metric);

// Input (Input.cpp) and panels (ViewerUi*.cpp).
void installInputCallbacks(ViewerState& s);
void drawPanels(ViewerState& s);
void drawLoadingPanel(ViewerState& s);
void drawModalitiesPanel(ViewerState& s);
void drawTransferFunctionEditor(ViewerState& s, std::size_t volumeLayer);
void drawPlaybackPanel(ViewerState& s);
void drawCameraPanel(ViewerState& s);
void drawViewsPanel(ViewerState& s);
void drawRegistrationPanel(ViewerState& s);
void drawExportPanel(ViewerState& s);
void drawHelpSection(ViewerState& s);

// The keyboard shortcuts, for the help panel and docs/USER_GUIDE.md.
struct Shortcut {
    const char* keys;
    const char* action;
};
const std::vector<Shortcut>& shortcuts();

}  // namespace phasecast::app
