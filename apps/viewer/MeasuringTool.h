// The viewer's measurement tool, as 3D Slicer's ruler and angle tools work: with it on (key D,
// or the Measurements panel), each left click in a slice, plane or 3D view puts a point on the
// data (exactly the point under the mouse on a slice or plane view's plane; the reference
// volume's first opaque hit along the ray in a 3D view: fusion/MeasurementViews.h pointOnData),
// two for a distance, three for an angle (the angle at the second). Between clicks the
// measurement follows the mouse with its value. A finished one joins scene.measurements under
// the tool's name: kept per phase, it takes the set at the MR frame shown, so that stepping to
// another frame and clicking again follows the same dimension over the cycle. Every edit of the
// measurements (place, delete) can be undone.
#pragma once

#include "fusion/Measurements.h"
#include "fusion/Scene.h"

#include <optional>
#include <string>
#include <vector>

namespace phasecast::app {

struct ViewerState;

// Undo and redo of measurement edits: the whole list before each (a session holds tens).
class MeasurementHistory {
public:
    void record(std::vector<fusion::Measurement> before, std::string what);
    bool undo(std::vector<fusion::Measurement>& list);
    bool redo(std::vector<fusion::Measurement>& list);
    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    std::string undoName() const { return undo_.empty() ? std::string() : undo_.back().what; }
    std::string redoName() const { return redo_.empty() ? std::string() : redo_.back().what; }
    static constexpr std::size_t Limit = 256;

private:
    struct Step {
        std::vector<fusion::Measurement> list;
        std::string what;
    };
    std::vector<Step> undo_, redo_;
};

struct MeasuringTool {
    bool active = false;
    fusion::MeasurementKind kind = fusion::MeasurementKind::Distance;
    bool perPhase = true;        // the set goes to the MR frame shown (a dimension over the cycle)
    char name[64] = "D1";        // the measurement the next points go to
    std::vector<dvec3> points;   // placed so far of the measurement being drawn (world, mm)
    std::optional<dvec3> hover;  // the point on the data under the mouse, while drawing
    std::size_t selected = 0;    // the Measurements table's selected row (measurement index)
    char csvFile[512] = "measurements.csv";
    char markupsFile[512] = "measurements.mrk.json";
    MeasurementHistory history;
};

// Turns the tool on for `kind` (a name of that kind that is free, unless the tool's name is
// already a measurement of that kind) or off (dropping the points being placed).
void startMeasuring(ViewerState& s, fusion::MeasurementKind kind);
void stopMeasuring(ViewerState& s);
// Key D: off -> distance -> angle -> off.
void cycleMeasuringTool(ViewerState& s);
// A left click at framebuffer pixel `pixel` (rows top-down) with the tool on: the next point,
// and the measurement once it has its points. False, with the reason in the status line, where
// the pixel is in no view or a 3D ray meets nothing opaque.
bool measuringClick(ViewerState& s, dvec2 pixel);
// The mouse at `pixel` while points are placed: the live end point (and value in the status line).
void measuringHover(ViewerState& s, dvec2 pixel);
// Backspace: the last point placed goes (false when there is none).
bool dropLastMeasuringPoint(ViewerState& s);
// Undo / redo of measurement edits, saying what in the status line.
void undoMeasurementEdit(ViewerState& s, bool redo);
// Deletes measurement `index` (one undo step).
void deleteMeasurement(ViewerState& s, std::size_t index);
// Before a picture is drawn: the measurement being placed, with the live point, drawn over the
// views beside the scene's (nothing when the tool has no point).
void showMeasuring(ViewerState& s);
// The world point measured at framebuffer pixel `pixel` of the views as s.views placed them
// (the whole framebuffer as one 3D view before any was placed); nothing, with `why`, where the
// pixel is in no view, the view shows nothing, or a 3D ray meets nothing opaque.
std::optional<dvec3> measuredPointAt(const ViewerState& s, dvec2 pixel, std::string& why);
// Places points (a whole set) into measurement `name` as the tool and the script's `measure` do:
// a new measurement, or the set at the MR frame shown of one of that name, kind and per-phase
// setting (another kind refused, std::invalid_argument). One undo step. Returns its label.
std::string placeMeasurement(ViewerState& s, const std::string& name, fusion::MeasurementKind kind, bool perPhase,
                             std::vector<dvec3> points);

// The Measurements panel: the tool, the list with delete, the table of values per MR frame
// (ED/ES marked), its CSV export and the markups export.
void drawMeasurementsPanel(ViewerState& s);

}  // namespace phasecast::app
