// The scripted measurement commands (their syntax is in the command table, ScriptActions.cpp): a distance or an angle
// placed by the pixels of the capture in any view (picked on the data as a click would:
// MeasuringTool.h measuredPointAt), for all phases or at the reference frame shown; the mouse
// over the views while the measuring tool places points; undo and redo of measurement edits
// with the tool on; the measurements saved as Slicer markups, their table per phase as CSV.
#include "viewer/MeasuringTool.h"
#include "viewer/Script.h"
#include "viewer/ViewerState.h"

#include "Options.h"
#include "fusion/MeasurementPhaseTable.h"
#include "io/scene/MeasurementCsv.h"
#include "io/scene/MeasurementMarkups.h"

#include <algorithm>
#include <stdexcept>

namespace phasecast::app {

namespace {

[[noreturn]] void refuse(const ScriptCommand& c, const std::string& why) {
    throw UsageError("--script: '" + c.text + "': " + why);
}

io::Overwrite overwriteArgument(const ScriptCommand& c) {
    if (c.args.size() > 1 && c.args[1] != "overwrite") refuse(c, "expected 'overwrite', got '" + c.args[1] + "'");
    return c.args.size() > 1 ? io::Overwrite::Yes : io::Overwrite::No;
}

void measure(ViewerState& s, const ScriptCommand& c) {
    if (s.scene.volumes.empty()) refuse(c, "the scene has no reference volume");
    const std::string& kindName = c.args.at(1);
    if (kindName != "line" && kindName != "angle") refuse(c, "expected line or angle");
    const auto kind = kindName == "line" ? fusion::MeasurementKind::Distance : fusion::MeasurementKind::Angle;
    const std::size_t coords = 2 * fusion::measurementPointCount(kind);
    const std::size_t rest = c.args.size() - 2;
    if (rest != coords && !(rest == coords + 1 && c.args.back() == "phase"))
        refuse(c, "expected " + std::to_string(coords) + " pixel coordinates, then optionally 'phase'");
    placeViewsAsCaptured(s);
    std::vector<dvec3> points;
    for (std::size_t i = 0; i < coords; i += 2) {
        std::string why;
        const auto p = measuredPointAt(s, {scriptNumber(c, 2 + i), scriptNumber(c, 3 + i)}, why);
        if (!p) refuse(c, why);
        points.push_back(*p);
    }
    try {
        s.report(placeMeasurement(s, c.args[0], kind, rest == coords + 1, std::move(points)));
    } catch (const std::invalid_argument& e) {
        refuse(c, e.what());
    }
}

}  // namespace

bool runMeasurementCommand(ViewerState& s, const ScriptCommand& c) {
    if (c.name == "measure") {
        measure(s, c);
    } else if (c.name == "unmeasure") {
        const auto& list = s.scene.measurements;
        const auto at = std::find_if(list.begin(), list.end(), [&](const fusion::Measurement& m) { return m.name == c.args[0]; });
        if (at == list.end()) refuse(c, "no measurement " + c.args[0]);
        deleteMeasurement(s, std::size_t(at - list.begin()));
    } else if (c.name == "hover") {
        placeViewsAsCaptured(s);
        measuringHover(s, {scriptNumber(c, 0), scriptNumber(c, 1)});
    } else if ((c.name == "undo" || c.name == "redo") && s.measuring.active) {
        const MeasurementHistory& h = s.measuring.history;
        if (!(c.name == "undo" ? h.canUndo() : h.canRedo())) refuse(c, "no measurement edit to " + c.name);
        undoMeasurementEdit(s, c.name == "redo");
    } else if (c.name == "markups") {
        if (s.scene.measurements.empty()) refuse(c, "no measurement to save");
        io::writeMeasurementMarkups(s.scene.measurements, c.args[0], overwriteArgument(c));
        s.report("measurements saved to " + c.args[0]);
    } else if (c.name == "measure-table") {
        if (s.scene.measurements.empty()) refuse(c, "no measurement to tabulate");
        io::writeMeasurementTableCsv(fusion::measurementPhaseTable(s.scene), c.args[0], overwriteArgument(c));
        s.report("measurement table saved to " + c.args[0]);
    } else {
        return false;
    }
    return true;
}

}  // namespace phasecast::app
