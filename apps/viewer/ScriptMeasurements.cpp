// The scripted measurement commands (their syntax is in Script.cpp): a distance or an angle
// placed by the pixels of the capture in any view (picked on the data as a click would:
// fusion/MeasurementViews.h pointOnData), for all phases or at the reference frame shown, and
// the measurements saved as Slicer markups.
#include "viewer/Script.h"
#include "viewer/ViewerState.h"

#include "Options.h"
#include "fusion/MeasurementViews.h"
#include "io/scene/MeasurementMarkups.h"

#include <stdexcept>

namespace phasecast::app {

namespace {

[[noreturn]] void refuse(const ScriptCommand& c, const std::string& why) {
    throw UsageError("--script: '" + c.text + "': " + why);
}

// The world point measured at framebuffer pixel (x, y) (rows top-down) of the views as captured.
dvec3 pointAtPixel(const ViewerState& s, const ScriptCommand& c, dvec2 pixel) {
    const ivec2 picture = s.framebufferSize();
    const fusion::SceneFrame frame = s.currentFrame();
    for (const render::PlacedView& v : s.views) {
        const double top = picture.y - (v.rect.origin.y + v.rect.size.y);
        const dvec2 local(pixel.x - v.rect.origin.x, pixel.y - top);
        if (!(local.x >= 0 && local.y >= 0 && local.x < v.rect.size.x && local.y < v.rect.size.y)) continue;
        if (v.view.spec.isSlice() && !v.geometry) refuse(c, "view " + v.view.spec.name() + " shows nothing");
        const auto world = fusion::pointOnData(s.scene, frame, s.scene.camera, v.geometry, v.rect.size, local);
        if (!world) refuse(c, "nothing opaque of " + s.scene.volumes.at(0).name + " under pixel " + std::to_string(int(pixel.x)) + ", " + std::to_string(int(pixel.y)));
        return *world;
    }
    refuse(c, "pixel " + std::to_string(int(pixel.x)) + ", " + std::to_string(int(pixel.y)) + " is in no view");
}

void measure(ViewerState& s, const ScriptCommand& c) {
    if (s.scene.volumes.empty()) refuse(c, "the scene has no reference volume");
    const std::string& kind = c.args.at(1);
    if (kind != "line" && kind != "angle") refuse(c, "expected line or angle");
    fusion::Measurement m;
    m.name = c.args[0];
    m.kind = kind == "line" ? fusion::MeasurementKind::Distance : fusion::MeasurementKind::Angle;
    const std::size_t coords = 2 * fusion::measurementPointCount(m.kind);
    const std::size_t rest = c.args.size() - 2;
    if (rest != coords && !(rest == coords + 1 && c.args.back() == "phase"))
        refuse(c, "expected " + std::to_string(coords) + " pixel coordinates, then optionally 'phase'");
    m.perPhase = rest == coords + 1;
    placeViewsAsCaptured(s);
    std::vector<dvec3> points;
    for (std::size_t i = 0; i < coords; i += 2) points.push_back(pointAtPixel(s, c, {scriptNumber(c, 2 + i), scriptNumber(c, 3 + i)}));
    const double phase = fusion::shownReferencePhase(s.scene, s.currentFrame());
    // A measurement of that name gets this set (another phase of it, or its new points).
    fusion::Measurement* target = nullptr;
    for (fusion::Measurement& existing : s.scene.measurements)
        if (existing.name == m.name) target = &existing;
    if (target && (target->kind != m.kind || target->perPhase != m.perPhase))
        refuse(c, "measurement " + m.name + " exists as another kind (delete it first: unmeasure " + m.name + ")");
    if (!target) target = &s.scene.measurements.emplace_back(std::move(m));
    try {
        fusion::Measurement edited = *target;
        fusion::setPointsAtPhase(edited, phase, std::move(points));
        fusion::validateMeasurement(edited);
        *target = std::move(edited);
    } catch (const std::invalid_argument& e) {
        if (target->sets.empty()) s.scene.measurements.pop_back();
        refuse(c, e.what());
    }
    const fusion::MeasurementPoints* set = fusion::pointsAtPhase(*target, phase);
    s.report(fusion::measurementLabel(*target, fusion::measurementValue(target->kind, *set)));
}

}  // namespace

bool runMeasurementCommand(ViewerState& s, const ScriptCommand& c) {
    if (c.name == "measure") {
        measure(s, c);
    } else if (c.name == "unmeasure") {
        auto& list = s.scene.measurements;
        const auto before = list.size();
        std::erase_if(list, [&](const fusion::Measurement& m) { return m.name == c.args[0]; });
        if (list.size() == before) refuse(c, "no measurement " + c.args[0]);
    } else if (c.name == "markups") {
        if (s.scene.measurements.empty()) refuse(c, "no measurement to save");
        if (c.args.size() > 1 && c.args[1] != "overwrite") refuse(c, "expected 'overwrite', got '" + c.args[1] + "'");
        io::writeMeasurementMarkups(s.scene.measurements, c.args[0], c.args.size() > 1 ? io::Overwrite::Yes : io::Overwrite::No);
        s.report("measurements saved to " + c.args[0]);
    } else {
        return false;
    }
    return true;
}

}  // namespace phasecast::app
