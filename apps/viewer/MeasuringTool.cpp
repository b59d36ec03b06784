// The measurement tool (MeasuringTool.h): points picked on the data by clicks, the measurement
// following the mouse until it has its points, its set placed at the MR frame shown, and the
// undo history of the measurement list.
#include "viewer/MeasuringTool.h"
#include "viewer/ViewerState.h"

#include "fusion/MeasurementViews.h"
#include "fusion/PhaseMapping.h"

#include <cstdio>
#include <stdexcept>

namespace phasecast::app {

namespace {

// The measurement of that name, or null.
fusion::Measurement* named(fusion::Scene& scene, const std::string& name) {
    for (fusion::Measurement& m : scene.measurements)
        if (m.name == name) return &m;
    return nullptr;
}

// "D1", "D2", ... (distances), "A1", ... (angles): the first that no measurement has.
std::string freeName(const fusion::Scene& scene, fusion::MeasurementKind kind) {
    const std::string prefix = kind == fusion::MeasurementKind::Angle ? "A" : "D";
    for (std::size_t i = 1;; ++i) {
        const std::string name = prefix + std::to_string(i);
        bool taken = false;
        for (const fusion::Measurement& m : scene.measurements) taken = taken || m.name == name;
        if (!taken) return name;
    }
}

void setToolName(MeasuringTool& t, const std::string& name) {
    std::snprintf(t.name, sizeof t.name, "%s", name.c_str());
}

// Whether a finished placement would replace points already there: then it is a new measurement.
bool wouldReplace(const fusion::Scene& scene, const MeasuringTool& t, double phase) {
    for (const fusion::Measurement& m : scene.measurements)
        if (m.name == t.name) return m.kind != t.kind || m.perPhase != t.perPhase || fusion::pointsAtPhase(m, phase);
    return false;
}

std::string frameText(const ViewerState& s) {
    const fusion::VolumeSequence* reference = s.scene.referenceSequence();
    if (!reference || reference->framePhases.empty()) return "";
    const std::size_t k = fusion::nearestFrame(reference->framePhases, s.clock.phase());
    const char* event = fusion::cardiacEventTag(fusion::cardiacEventAt(s.scene, s.clock.phase()));
    return " at frame " + std::to_string(k + 1) + " of " + std::to_string(reference->framePhases.size()) +
           (*event ? std::string(" (") + event + ")" : std::string());
}

}  // namespace

void MeasurementHistory::record(std::vector<fusion::Measurement> before, std::string what) {
    redo_.clear();
    undo_.push_back({std::move(before), std::move(what)});
    if (undo_.size() > Limit) undo_.erase(undo_.begin());
}

bool MeasurementHistory::undo(std::vector<fusion::Measurement>& list) {
    if (undo_.empty()) return false;
    Step step = std::move(undo_.back());
    undo_.pop_back();
    std::swap(step.list, list);
    redo_.push_back(std::move(step));
    return true;
}

bool MeasurementHistory::redo(std::vector<fusion::Measurement>& list) {
    if (redo_.empty()) return false;
    Step step = std::move(redo_.back());
    redo_.pop_back();
    std::swap(step.list, list);
    undo_.push_back(std::move(step));
    return true;
}

void startMeasuring(ViewerState& s, fusion::MeasurementKind kind) {
    MeasuringTool& t = s.measuring;
    const fusion::Measurement* current = named(s.scene, t.name);
    if (!(current && current->kind == kind) && !(t.active && t.kind == kind)) setToolName(t, freeName(s.scene, kind));
    t.active = true;
    t.kind = kind;
    t.points.clear();
    t.hover.reset();
    s.landmarks.mode = Landmarking::Mode::Off;  // a click places one thing
    s.report(std::string("measure: click ") + (kind == fusion::MeasurementKind::Angle ? "3 points (the angle at the second)" : "2 points") +
             " on the data for " + t.name);
}

void stopMeasuring(ViewerState& s) {
    s.measuring.active = false;
    s.measuring.points.clear();
    s.measuring.hover.reset();
}

void cycleMeasuringTool(ViewerState& s) {
    const MeasuringTool& t = s.measuring;
    if (!t.active) startMeasuring(s, fusion::MeasurementKind::Distance);
    else if (t.kind == fusion::MeasurementKind::Distance) startMeasuring(s, fusion::MeasurementKind::Angle);
    else {
        stopMeasuring(s);
        s.report("measure: off");
    }
}

std::optional<dvec3> measuredPointAt(const ViewerState& s, dvec2 pixel, std::string& why) {
    if (s.scene.volumes.empty()) {
        why = "the scene has no reference volume";
        return std::nullopt;
    }
    const ivec2 picture = s.framebufferSize();
    const fusion::SceneFrame frame = s.currentFrame();
    const std::string under = "nothing opaque of " + s.scene.volumes[0].name + " under pixel " + std::to_string(int(pixel.x)) + ", " +
                              std::to_string(int(pixel.y));
    if (s.views.empty()) {  // before the first frame: the whole picture is one 3D view
        auto world = fusion::pointOnData(s.scene, frame, s.scene.camera, std::nullopt, picture, pixel);
        if (!world) why = under;
        return world;
    }
    for (const render::PlacedView& v : s.views) {
        const double top = picture.y - (v.rect.origin.y + v.rect.size.y);
        const dvec2 local(pixel.x - v.rect.origin.x, pixel.y - top);
        if (!(local.x >= 0 && local.y >= 0 && local.x < v.rect.size.x && local.y < v.rect.size.y)) continue;
        if (v.view.spec.isSlice() && !v.geometry) {
            why = "view " + v.view.spec.name() + " shows nothing";
            return std::nullopt;
        }
        auto world = fusion::pointOnData(s.scene, frame, s.scene.camera, v.geometry, v.rect.size, local);
        if (!world) why = under;
        return world;
    }
    why = "pixel " + std::to_string(int(pixel.x)) + ", " + std::to_string(int(pixel.y)) + " is in no view";
    return std::nullopt;
}

std::string placeMeasurement(ViewerState& s, const std::string& name, fusion::MeasurementKind kind, bool perPhase,
                             std::vector<dvec3> points) {
    std::vector<fusion::Measurement>& list = s.scene.measurements;
    const double phase = fusion::shownReferencePhase(s.scene, s.currentFrame());
    fusion::Measurement* target = named(s.scene, name);
    if (target && (target->kind != kind || target->perPhase != perPhase))
        throw std::invalid_argument("measurement " + name + " exists as another kind (delete it first)");
    if (!target && list.size() >= fusion::MaxMeasurements)
        throw std::invalid_argument("at most " + std::to_string(fusion::MaxMeasurements) + " measurements");
    fusion::Measurement edited = target ? *target : fusion::Measurement{name, kind, perPhase, {}};
    fusion::setPointsAtPhase(edited, phase, std::move(points));
    fusion::validateMeasurement(edited);
    std::vector<fusion::Measurement> before = list;
    if (target) *target = edited;
    else list.push_back(edited);
    s.measuring.history.record(std::move(before), "measure " + name);
    return fusion::measurementLabel(edited, fusion::measurementValue(kind, *fusion::pointsAtPhase(edited, phase)));
}

bool measuringClick(ViewerState& s, dvec2 pixel) {
    MeasuringTool& t = s.measuring;
    std::string why;
    const std::optional<dvec3> point = measuredPointAt(s, pixel, why);
    if (!point) {
        s.report("measure: " + why, true);
        return false;
    }
    t.points.push_back(*point);
    t.hover = *point;
    const std::size_t wanted = fusion::measurementPointCount(t.kind);
    if (t.points.size() < wanted) {
        s.report("measure: point " + std::to_string(t.points.size()) + " of " + std::to_string(wanted) + " placed");
        return true;
    }
    const double phase = fusion::shownReferencePhase(s.scene, s.currentFrame());
    if (wouldReplace(s.scene, t, phase) || !*t.name) setToolName(t, freeName(s.scene, t.kind));
    std::vector<dvec3> points = std::move(t.points);
    t.points.clear();
    t.hover.reset();
    try {
        const std::string label = placeMeasurement(s, t.name, t.kind, t.perPhase, std::move(points));
        s.report(label + (t.perPhase ? frameText(s) + "; step to another frame and click again to measure " + std::string(t.name) + " there"
                                     : std::string(" (all phases)")));
    } catch (const std::invalid_argument& e) {
        s.report(std::string("measure: ") + e.what(), true);
        return false;
    }
    return true;
}

void measuringHover(ViewerState& s, dvec2 pixel) {
    MeasuringTool& t = s.measuring;
    if (!t.active || t.points.empty()) return;
    std::string why;
    t.hover = measuredPointAt(s, pixel, why);
}

bool dropLastMeasuringPoint(ViewerState& s) {
    MeasuringTool& t = s.measuring;
    if (t.points.empty()) return false;
    t.points.pop_back();
    s.report("measure: point " + std::to_string(t.points.size() + 1) + " removed");
    return true;
}

void undoMeasurementEdit(ViewerState& s, bool redo) {
    MeasurementHistory& h = s.measuring.history;
    const std::string what = redo ? h.redoName() : h.undoName();
    if (redo ? h.redo(s.scene.measurements) : h.undo(s.scene.measurements))
        s.report(std::string(redo ? "redo: " : "undo: ") + what);
    else
        s.report(redo ? "nothing to redo" : "nothing to undo");
}

void deleteMeasurement(ViewerState& s, std::size_t index) {
    std::vector<fusion::Measurement>& list = s.scene.measurements;
    if (index >= list.size()) return;
    std::vector<fusion::Measurement> before = list;
    const std::string name = list[index].name;
    list.erase(list.begin() + std::ptrdiff_t(index));
    s.measuring.history.record(std::move(before), "delete " + name);
    if (s.measuring.selected >= list.size() && !list.empty()) s.measuring.selected = list.size() - 1;
    s.report("measurement " + name + " deleted (Ctrl+Z undoes)");
}

void showMeasuring(ViewerState& s) {
    if (!s.view) return;
    const MeasuringTool& t = s.measuring;
    std::vector<dvec3> points = t.points;
    if (t.hover && !points.empty()) points.push_back(*t.hover);
    std::optional<fusion::Measurement> drawn;
    if (t.active && points.size() >= 2) {
        // An angle with one arm so far shows that arm's length.
        const bool whole = points.size() == fusion::measurementPointCount(t.kind);
        drawn = fusion::Measurement{whole ? std::string(t.name) : std::string(t.name) + " arm",
                                    whole ? t.kind : fusion::MeasurementKind::Distance, false, {{0.0, points}}};
        try {
            fusion::validateMeasurement(*drawn);
        } catch (const std::invalid_argument&) {
            drawn.reset();  // the mouse on a point placed: no direction yet
        }
    }
    s.view->setExtraMeasurement(std::move(drawn));
}

}  // namespace phasecast::app
