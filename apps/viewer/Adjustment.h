// Interactive adjustment in the viewer (issue 11): dragging the selected moving modality in a
// slice or plane view (translate in the view's plane, rotate about the world cursor around the
// view's normal; fusion/PoseDrag), the fan's handles in a plane view (fusion/FanHandles), and the
// user's calibration of a plane without a scale or cardiac timing of its own (a pixel size or
// image depth, R peaks marked on the timeline, the beat that plays; io/UserCalibration).
// The state lives in ViewerState::adjust; keys, panels and the script call these functions.
#pragma once

#include "fusion/FanHandles.h"
#include "fusion/PlanePlacement.h"
#include "fusion/Registration.h"
#include "fusion/Views.h"

#include <map>
#include <optional>

namespace phasecast::app {

struct ViewerState;
struct ScriptCommand;

struct Adjustment {
    struct ModalityDrag {
        std::size_t modality = 0;
        bool rotate = false;
        bool allPhases = true;
        dvec2 press{0.0};             // view pixel where the drag began
        fusion::SliceGeometry view;   // the view as it was then: the drag's frame
        dvec3 pivot{0.0};             // the world cursor
        fusion::Registration before;  // composed with the drag's motion
        double phase = 0.0;           // the phase whose key moves (one phase only)
    };
    struct FanDrag {
        std::size_t plane = 0;
        fusion::FanHandle handle = fusion::FanHandle::Apex;
        dvec2 viewOrigin{0.0};        // the view's top-left corner in framebuffer pixels (rows down)
        fusion::SliceGeometry view;
        dmat4 textureFromWorld{1.0};  // the plane's frame at the press
    };
    std::optional<ModalityDrag> modalityDrag;
    std::optional<FanDrag> fanDrag;
    dvec2 dragViewOrigin{0.0};  // the modality drag's view, top-left corner in framebuffer pixels
    bool handles = true;        // the move/rotate handles in slice views
    bool editFan = false;       // the fan's handles in plane views
    float mmPerPixel = 0.3f, depthMm = 150.0f;  // the calibration form
    // The echo view each plane was last laid out in (fusion/PlanePlacement.h), by plane index,
    // for the Modalities panel's choice. A saved session holds the pose.
    std::map<std::size_t, fusion::EchoView> echoViews;
};

// A left press at framebuffer pixel `pixel` (rows top-down): on a fan handle of a plane view
// (while editing the fan), on the move or rotate handle of a slice view, or anywhere in a slice
// view with Ctrl (Ctrl+Shift: rotate). Returns whether a drag began.
bool beginAdjustmentDrag(ViewerState& s, dvec2 pixel, bool ctrl, bool shift);
// The drag's new position; false when none is in progress.
bool moveAdjustmentDrag(ViewerState& s, dvec2 pixel);
void endAdjustmentDrag(ViewerState& s);

// The whole drag of modality m from framebuffer pixel `from` to `to` in the slice view under
// `from` (the script's `drag`). Throws UsageError when no slice view is there or m is the reference.
void dragModality(ViewerState& s, std::size_t m, dvec2 from, dvec2 to, bool rotate, bool allPhases);
// Moves handle `handle` of plane m's fan to framebuffer pixel `to` of its plane view (the script's `fan`).
void moveFanHandle(ViewerState& s, std::size_t m, fusion::FanHandle handle, dvec2 to);

// The user's calibration of plane m (a modality index): square pixels of mmPerPixel (0: the
// file's), R peaks at frames of the images as read, the beat that plays. Each applies it at once
// (io::applyPlaneCalibration) and reports; a value that does not fit throws io::InputError.
// A new scale keeps the picture: the fan's radii (mm) scale with the pixels, so the fan stays on
// the same pixels, and a plane with one pose keeps its fan's centre
// where it was.
void setPixelSize(ViewerState& s, std::size_t m, double mmPerPixel);
// Lays plane m out in a standard echo view (fusion/PlanePlacement.h), centred on the cursor:
// its pose is replaced, its registration kept (the Modalities panel, the script's `echo-view`).
void setEchoView(ViewerState& s, std::size_t m, fusion::EchoView view);
void markRPeak(ViewerState& s, std::size_t m, std::optional<int> frame);  // nothing: the frame shown now
void clearRPeaks(ViewerState& s, std::size_t m);
void chooseBeat(ViewerState& s, std::size_t m, int beat);

// The handles over the views (ImGui's foreground), the calibration panel, the script commands.
void drawAdjustmentHandles(ViewerState& s);
void drawCalibrationPanel(ViewerState& s);
void drawRPeakControls(ViewerState& s);  // in the playback panel: "mark R here", the beat
// Where modality m's marked R peaks fall on the timeline (the reference's end-diastole); nothing
// when it has none.
std::optional<double> markedRPeakPhase(const ViewerState& s, std::size_t m);
// Runs `drag`, `fan`, `scale`, `rpeak` and `beat`; false for any other command.
bool runAdjustmentCommand(ViewerState& s, const ScriptCommand& c);

}  // namespace phasecast::app
