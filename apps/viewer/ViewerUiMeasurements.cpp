// The Measurements panel: the measuring tool (distance, angle, per phase or for all phases, the
// name the next points go to), the list of measurements with delete and undo, the table of each
// measurement's value at every MR frame with ED and ES marked and the change from ED to ES, and
// its exports: the table as CSV, the measurements as Slicer markups.
#include "viewer/MeasuringTool.h"
#include "viewer/ViewerState.h"

#include "fusion/MeasurementPhaseTable.h"
#include "fusion/PhaseMapping.h"
#include "io/scene/MeasurementCsv.h"
#include "io/scene/MeasurementMarkups.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace phasecast::app {

namespace {

// ImGui tables hold a bounded number of columns; the CSV has every measurement.
constexpr std::size_t ShownColumns = 12;

io::Overwrite overwriteOf(const ViewerState& s) { return s.form.overwrite ? io::Overwrite::Yes : io::Overwrite::No; }

void drawTool(ViewerState& s) {
    MeasuringTool& t = s.measuring;
    const bool distance = t.active && t.kind == fusion::MeasurementKind::Distance;
    const bool angle = t.active && t.kind == fusion::MeasurementKind::Angle;
    if (ImGui::RadioButton("off", !t.active)) stopMeasuring(s);
    ImGui::SameLine();
    if (ImGui::RadioButton("distance (D)", distance) && !distance) startMeasuring(s, fusion::MeasurementKind::Distance);
    ImGui::SameLine();
    if (ImGui::RadioButton("angle (D D)", angle) && !angle) startMeasuring(s, fusion::MeasurementKind::Angle);
    ImGui::InputText("name", t.name, sizeof t.name);
    ImGui::Checkbox("per phase (at the MR frame shown)", &t.perPhase);
    if (t.active) {
        const std::size_t wanted = fusion::measurementPointCount(t.kind);
        ImGui::TextWrapped("Click point %zu of %zu on the data in a slice, plane or 3D view (Backspace: the last point, Esc: stop).",
                           t.points.size() + 1, wanted);
    }
    ImGui::BeginDisabled(!t.history.canUndo());
    if (ImGui::Button("Undo")) undoMeasurementEdit(s, false);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!t.history.canRedo());
    if (ImGui::Button("Redo")) undoMeasurementEdit(s, true);
    ImGui::EndDisabled();
}

std::string cell(const std::optional<double>& v, fusion::MeasurementKind kind) {
    if (!v) return "-";
    char text[32];
    std::snprintf(text, sizeof text, kind == fusion::MeasurementKind::Angle ? "%.1f\xC2\xB0" : "%.1f", *v);
    return text;
}

// The measurements, one line each: select (the tool's name becomes it), delete.
void drawList(ViewerState& s) {
    std::vector<fusion::Measurement>& list = s.scene.measurements;
    std::optional<std::size_t> erase;
    for (std::size_t i = 0; i < list.size(); ++i) {
        ImGui::PushID(int(i));
        const fusion::Measurement& m = list[i];
        char line[160];
        std::snprintf(line, sizeof line, "%s  (%s, %s)", m.name.c_str(), m.kind == fusion::MeasurementKind::Angle ? "angle" : "distance",
                      m.perPhase ? (std::to_string(m.sets.size()) + (m.sets.size() == 1 ? " frame" : " frames")).c_str() : "all phases");
        if (ImGui::Selectable(line, s.measuring.selected == i, 0, ImVec2(ImGui::GetContentRegionAvail().x - 60, 0))) {
            s.measuring.selected = i;
            std::snprintf(s.measuring.name, sizeof s.measuring.name, "%s", m.name.c_str());
            s.measuring.kind = m.kind;
            s.measuring.perPhase = m.perPhase;
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("Delete")) erase = i;
        ImGui::PopID();
    }
    if (erase) deleteMeasurement(s, *erase);
}

// One row per MR frame, one column per measurement; the row of the frame shown is highlighted,
// a click on a row's frame goes to it.
void drawTable(ViewerState& s, const fusion::MeasurementPhaseTable& table) {
    const std::size_t columns = std::min(table.names.size(), ShownColumns);
    const fusion::VolumeSequence* reference = s.scene.referenceSequence();
    const std::size_t shown = reference ? fusion::nearestFrame(reference->framePhases, s.clock.phase()) : 0;
    const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_ScrollX;
    const float height = ImGui::GetTextLineHeightWithSpacing() * float(std::min<std::size_t>(table.rows.size(), 12) + 1.5f);
    if (!ImGui::BeginTable("per phase", int(columns) + 2, flags, ImVec2(0, height))) return;
    ImGui::TableSetupScrollFreeze(2, 1);
    ImGui::TableSetupColumn("frame");
    ImGui::TableSetupColumn("event");
    for (std::size_t c = 0; c < columns; ++c)
        ImGui::TableSetupColumn((table.names[c] + (table.kinds[c] == fusion::MeasurementKind::Angle ? " (\xC2\xB0)" : " (mm)")).c_str());
    ImGui::TableHeadersRow();
    for (const fusion::MeasurementPhaseRow& row : table.rows) {
        ImGui::TableNextRow();
        if (row.frame == shown) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, ImGui::GetColorU32(ImVec4(0.3f, 0.3f, 0.1f, 1)));
        ImGui::TableNextColumn();
        char frame[16];
        std::snprintf(frame, sizeof frame, "%zu", row.frame + 1);
        if (ImGui::Selectable(frame, row.frame == shown)) scrubPhase(s, row.phase);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(fusion::cardiacEventTag(row.event));
        for (std::size_t c = 0; c < columns; ++c) {
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(cell(row.values[c], table.kinds[c]).c_str());
        }
    }
    ImGui::EndTable();
    if (columns < table.names.size())
        ImGui::TextWrapped("the first %zu of %zu measurements shown; the CSV has all", columns, table.names.size());
}

// "LV: ED 41.0 mm, ES 27.5 mm, -13.5 mm (-33 %)" for each measurement with both.
void drawEdToEs(const fusion::MeasurementPhaseTable& table) {
    const bool events = std::any_of(table.rows.begin(), table.rows.end(), [](const auto& r) { return r.event != fusion::CardiacEvent::None; });
    if (!events) ImGui::TextWrapped("No ED or ES in this data: mark the frame shown with E (ED) or Shift+E (ES).");
    for (std::size_t c = 0; c < table.names.size(); ++c) {
        const auto change = fusion::endDiastoleToEndSystole(table, c);
        if (!change) continue;
        double ed = 0;
        for (const auto& row : table.rows)
            if (row.event == fusion::CardiacEvent::EndDiastole && row.values[c]) {
                ed = *row.values[c];
                break;
            }
        const char* unit = table.kinds[c] == fusion::MeasurementKind::Angle ? "\xC2\xB0" : " mm";
        if (ed != 0)
            ImGui::TextWrapped("%s: ED %.1f%s, ES %.1f%s, %+.1f%s (%+.0f %%)", table.names[c].c_str(), ed, unit, ed + *change, unit,
                               *change, unit, 100.0 * *change / ed);
        else
            ImGui::TextWrapped("%s: ED %.1f%s, ES %.1f%s", table.names[c].c_str(), ed, unit, ed + *change, unit);
    }
}

}  // namespace

void drawMeasurementsPanel(ViewerState& s) {
    drawTool(s);
    if (s.scene.measurements.empty()) {
        ImGui::TextWrapped("No measurement yet: press D (or choose distance) and click two points.");
        return;
    }
    ImGui::Separator();
    drawList(s);
    ImGui::Separator();
    const fusion::MeasurementPhaseTable table = fusion::measurementPhaseTable(s.scene);
    drawTable(s, table);
    drawEdToEs(table);
    MeasuringTool& t = s.measuring;
    ImGui::InputText("table (.csv)", t.csvFile, sizeof t.csvFile);
    if (ImGui::Button("Save table CSV"))
        guarded(s, [&] {
            io::writeMeasurementTableCsv(table, t.csvFile, overwriteOf(s));
            s.report("measurement table saved to " + std::string(t.csvFile));
        });
    ImGui::InputText("markups (.mrk.json)", t.markupsFile, sizeof t.markupsFile);
    if (ImGui::Button("Save markups"))
        guarded(s, [&] {
            io::writeMeasurementMarkups(s.scene.measurements, t.markupsFile, overwriteOf(s));
            s.report("measurements saved to " + std::string(t.markupsFile));
        });
}

}  // namespace phasecast::app
