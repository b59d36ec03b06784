// The registration panel: nudges of the selected modality (this phase or all phases), landmark
// pairs (LPS mm, editable, with undo and redo) with FRE/TRE and the fitted registration, saving
// it as an ITK transform file.
#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

#include "io/InputError.h"

#include <imgui.h>

#include <cmath>
#include <utility>

namespace phasecast::app {

namespace {

// The confirmation a poor landmark fit needs before it becomes the modality's registration.
void drawPoorFitConfirmation(ViewerState& s) {
    Landmarking& l = s.landmarks;
    if (!ImGui::BeginPopupModal("Apply a poor landmark fit?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("%s", l.fitSummary().c_str());
    ImGui::TextUnformatted("The pairs do not agree with one rigid motion: a pair may be misplaced, or on another phase.");
    if (ImGui::Button("Apply anyway") && l.fitted) {
        *fieldsOf(s.scene, l.modality).registration = *l.fitted;
        s.report("landmark fit applied as accepted: " + l.fitSummary(), true);
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

// An LPS point of pair i, typed or dragged (0.1 mm per pixel); the whole drag or the typing is
// one undo step.
void editPoint(Landmarking& l, std::size_t i, bool reference) {
    LandmarkPair& p = l.pairs[i];
    const LandmarkPair before = p;
    ImGui::SetNextItemWidth(165);
    ImGui::DragScalarN(reference ? "##ref" : "##mod", ImGuiDataType_Double, reference ? &p.reference.x : &p.modality.x, 3, 0.1f,
                       nullptr, nullptr, "%.2f");
    if (ImGui::IsItemActivated()) {
        std::vector<LandmarkPair> start = l.pairs;
        start[i] = before;  // as it was before this frame's change, if any
        l.beginEdit(std::move(start));
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) l.endEdit("move pair " + std::to_string(i + 1));
}

void drawUndoRedo(ViewerState& s) {
    const LandmarkHistory& h = s.landmarks.history;
    ImGui::BeginDisabled(!h.canUndo());
    if (ImGui::Button("Undo")) undoLandmarkEdit(s, false);
    ImGui::EndDisabled();
    if (h.canUndo() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s (Ctrl+Z)", h.undoName().c_str());
    ImGui::SameLine();
    ImGui::BeginDisabled(!h.canRedo());
    if (ImGui::Button("Redo")) undoLandmarkEdit(s, true);
    ImGui::EndDisabled();
    if (h.canRedo() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s (Ctrl+Shift+Z, Ctrl+Y)", h.redoName().c_str());
}

// The pairs: phase, both points in LPS mm (editable), target, residual of the last fit.
void drawLandmarkTable(ViewerState& s) {
    Landmarking& l = s.landmarks;
    if (l.modality == 0 || l.modality >= modalityCount(s.scene)) selectLandmarkModality(l, s.scene, 1);
    ImGui::Text("landmarks on %s", fieldsOf(s.scene, l.modality).name->c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("use the selected")) selectLandmarkModality(l, s.scene, s.selected);
    bool on = l.mode != Landmarking::Mode::Off;
    if (ImGui::Checkbox("place by clicking (L)", &on)) l.mode = on ? Landmarking::Mode::Reference : Landmarking::Mode::Off;
    if (on)
        ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "click the %s",
                           l.mode == Landmarking::Mode::Reference ? "reference: a slice view, or its surface in 3D"
                                                                  : "same point on the modality (its plane view, or 3D)");
    ImGui::Checkbox("one transform for all phases (pooled)", &l.pooled);
    ImGui::SameLine();
    drawUndoRedo(s);
    // Two lines a pair (the MR's point over the modality's), so that the table fits the panel.
    if (ImGui::BeginTable("pairs", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("#");
        ImGui::TableSetupColumn("phase");
        ImGui::TableSetupColumn("L P S (mm): MR / modality");
        ImGui::TableSetupColumn("target");
        ImGui::TableSetupColumn("residual");
        ImGui::TableHeadersRow();
        int erase = -1;
        for (std::size_t i = 0; i < l.pairs.size(); ++i) {
            ImGui::PushID(int(i));
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::Text("%zu", i + 1);
            if (ImGui::SmallButton("x")) erase = int(i);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", l.pairs[i].phase);
            ImGui::TableNextColumn();
            editPoint(l, i, true);
            editPoint(l, i, false);
            ImGui::TableNextColumn();
            bool target = l.pairs[i].target;
            if (ImGui::Checkbox("##t", &target)) l.setTarget(i, target);
            ImGui::TableNextColumn();
            const LandmarkPair& p = l.pairs[i];
            if (l.fitted) ImGui::Text("%.2f mm", glm::length(p.reference - transformPoint(l.fitted->at(p.phase), p.modality)));
            ImGui::PopID();
        }
        ImGui::EndTable();
        if (erase >= 0) l.erasePair(std::size_t(erase));
    }
}

}  // namespace

void drawRegistrationPanel(ViewerState& s) {
    if (modalityCount(s.scene) < 2) {
        ImGui::TextDisabled("one modality only: nothing to register");
        return;
    }
    if (s.selected == 0) s.selected = 1;  // the reference does not move
    ModalityFields f = fieldsOf(s.scene, s.selected);
    // Wrapped: a long layer name must not push the panel wider than the side bar (1280x640).
    ImGui::TextWrapped("moving: %s (select it in Modalities)", f.name->c_str());
    ImGui::TextDisabled("%s", f.registration->isIdentity() ? "no registration"
                              : f.registration->referenceFromModality.size() == 1
                                  ? "one transform for all phases"
                                  : "one transform per phase");
    ImGui::Checkbox("all phases", &s.nudgeAllPhases);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    ImGui::DragFloat("mm", &s.nudgeMm, 0.1f, 0.1f, 50.0f, "%.1f");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    ImGui::DragFloat("deg", &s.nudgeDegrees, 0.1f, 0.1f, 45.0f, "%.1f");
    const char* axes[3] = {"L", "P", "S"};
    for (int a = 0; a < 3; ++a) {
        ImGui::PushID(a);
        dvec3 t(0.0), r(0.0);
        if (ImGui::Button("-")) t[a] = -s.nudgeMm;
        ImGui::SameLine();
        if (ImGui::Button("+")) t[a] = s.nudgeMm;
        ImGui::SameLine();
        ImGui::Text("move %s   ", axes[a]);
        ImGui::SameLine();
        if (ImGui::Button("-##r")) r[a] = -s.nudgeDegrees;
        ImGui::SameLine();
        if (ImGui::Button("+##r")) r[a] = s.nudgeDegrees;
        ImGui::SameLine();
        ImGui::Text("rotate about %s", axes[a]);
        if (t != dvec3(0.0) || r != dvec3(0.0)) nudgeRegistration(s, s.selected, t, r, s.nudgeAllPhases);
        ImGui::PopID();
    }
    if (ImGui::Button("Clear the registration")) *f.registration = {};
    // The same registration as `phasecast register`, every phase from the current pose.
    if (ImGui::Button("Register (NMI)")) guarded(s, [&] { registerModality(s, s.selected, fusion::RegistrationMetric::Nmi); });
    ImGui::SameLine();
    if (ImGui::Button("Register (LC2)")) guarded(s, [&] { registerModality(s, s.selected, fusion::RegistrationMetric::Lc2); });
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("fine steps: Alt + arrows / Page Up/Down, 0.1 mm; with Shift 0.1 deg");
    ImGui::PopStyleColor();

    ImGui::Separator();
    drawLandmarkTable(s);
    Landmarking& l = s.landmarks;
    // Pairs from a file of the field: MNI .tag (IBIS, MINC, CustusX), Slicer .mrk.json, pairs text.
    static char pairsFile[512] = "", movingMarkups[512] = "";
    ImGui::SetNextItemWidth(200);
    ImGui::InputText("pairs file", pairsFile, sizeof pairsFile);
    ImGui::SameLine();
    if (ImGui::Button("load pairs")) guarded(s, [&] { loadLandmarkFile(s, pairsFile, movingMarkups); });
    ImGui::SetNextItemWidth(200);
    ImGui::InputText("moving .mrk.json", movingMarkups, sizeof movingMarkups);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("with the MR's Slicer .mrk.json: the moving modality's, paired by label");
    if (ImGui::Button("Fit")) l.fit();
    ImGui::SameLine();
    if (l.fitted && ImGui::Button("Apply to the modality")) {
        // A poor fit is applied only once the user confirms it (Landmarking::poorFit).
        if (l.poorFit()) ImGui::OpenPopup("Apply a poor landmark fit?");
        else *fieldsOf(s.scene, l.modality).registration = *l.fitted;
    }
    drawPoorFitConfirmation(s);
    ImGui::SameLine();
    if (ImGui::Button("Clear pairs")) l.clearPairs();
    if (l.fitted) {
        const ImVec4 colour = l.poorFit() ? ImVec4(1, 0.5f, 0.3f, 1) : ImVec4(0.75f, 1, 0.75f, 1);
        ImGui::TextColored(colour, "FRE %.1f mm", l.freMm);
        ImGui::SameLine();
        if (std::isnan(l.treMm)) ImGui::TextDisabled("TRE: mark pairs as targets");
        else ImGui::TextColored(colour, "TRE %.1f mm", l.treMm);
        if (l.poorFit())
            ImGui::TextColored(colour, "poor fit (FRE > %.0f mm or TRE > %.0f mm): check the pairs", Landmarking::kPoorFreMm,
                               Landmarking::kPoorTreMm);
    } else if (!l.message.empty()) {
        ImGui::TextColored(ImVec4(1, 0.5f, 0.5f, 1), "%s", l.message.c_str());
    }

    ImGui::Separator();
    ImGui::InputText("ITK file", s.form.itkFile, sizeof s.form.itkFile);
    if (ImGui::Button("Save this phase's transform as ITK"))
        guarded(s, [&] { saveRegistrationItk(s, s.selected, s.form.itkFile, s.form.overwrite ? io::Overwrite::Yes : io::Overwrite::No); });
}

}  // namespace phasecast::app
