// The playback panel: play/pause, steps, heart rate, speed, loop, and a timeline with one row
// per modality showing where its frames fall in the cycle, ED and ES marked above them; click or
// drag it to scrub. ED/ES can be set at the frame shown.
#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

#include "fusion/CardiacEvents.h"
#include "fusion/PhaseMapping.h"

#include <imgui.h>

#include <algorithm>

namespace phasecast::app {

namespace {
// Where ED and ES are and where they came from; buttons set them at the frame shown.
void drawCardiacEvents(ViewerState& s) {
    const fusion::CardiacEventPhases e = fusion::cardiacEventPhases(s.scene);
    const auto describe = [](const char* tag, const std::optional<double>& phase, fusion::EventSource source) {
        if (phase) ImGui::Text("%s at phase %.3f (%s)", tag, *phase, fusion::eventSourceName(source));
        else ImGui::TextDisabled("%s unknown: set it at the frame shown", tag);
    };
    describe("ED", e.endDiastole, e.endDiastoleSource);
    describe("ES", e.endSystole, e.endSystoleSource);
    if (ImGui::Button("ED here (E)")) markCardiacEvent(s, fusion::CardiacEvent::EndDiastole);
    ImGui::SameLine();
    if (ImGui::Button("ES here (Shift+E)")) markCardiacEvent(s, fusion::CardiacEvent::EndSystole);
    ImGui::SameLine();
    if (ImGui::Button("Data's ED/ES")) clearCardiacEvents(s);
}
}  // namespace

void drawPlaybackPanel(ViewerState& s) {
    if (ImGui::Button(s.clock.playing() ? "Pause" : "Play", ImVec2(60, 0))) s.clock.toggle();
    ImGui::SameLine();
    if (ImGui::ArrowButton("##back", ImGuiDir_Left)) stepPhase(s, -1);
    ImGui::SameLine();
    if (ImGui::ArrowButton("##forward", ImGuiDir_Right)) stepPhase(s, +1);
    ImGui::SameLine();
    bool loop = s.clock.loop();
    if (ImGui::Checkbox("loop", &loop)) s.clock.setLoop(loop);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("play the heart cycle over and over; off: stop at the end of the beat");
    ImGui::SameLine();
    // Not "cycle 13" beside "loop", which read as a setting: how many beats have played.
    ImGui::TextDisabled("%d %s played", s.clock.cycle(), s.clock.cycle() == 1 ? "beat" : "beats");
    float bpm = float(s.clock.heartRate());
    if (!s.clock.rPeaks().empty()) ImGui::TextDisabled("heart rate from %zu R peaks", s.clock.rPeaks().size());
    else if (ImGui::SliderFloat("heart rate (bpm)", &bpm, 20.0f, 200.0f, "%.0f")) s.clock.setHeartRate(bpm);
    float speed = float(s.clock.speed());
    if (ImGui::SliderFloat("speed", &speed, 0.05f, 4.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) s.clock.setSpeed(speed);
    float phase = float(s.clock.phase());
    if (ImGui::SliderFloat("phase", &phase, 0.0f, 0.9999f, "%.3f")) scrubPhase(s, phase);

    drawCardiacEvents(s);
    drawRPeakControls(s);  // cines without timing: R peaks marked here (Adjustment.h)

    // Timeline: a row of ED/ES marks, then one row per modality.
    const fusion::CardiacEventPhases events = fusion::cardiacEventPhases(s.scene);
    const std::size_t rows = modalityCount(s.scene) + 1;
    const float rowHeight = 16.0f;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = std::max(100.0f, ImGui::GetContentRegionAvail().x);
    // Room for the longest name (whole, not cut), up to 40 % of the track.
    float labelWidth = ImGui::CalcTextSize("ED / ES").x;
    for (std::size_t i = 0; i + 1 < rows; ++i) labelWidth = std::max(labelWidth, ImGui::CalcTextSize(fieldsOf(s.scene, i).name->c_str()).x);
    labelWidth = std::min(labelWidth + 10.0f, 0.4f * width);
    const float trackWidth = width - labelWidth;
    const ImVec2 size(width, rowHeight * float(rows) + 4);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(25, 25, 30, 255));
    const double phi = s.clock.phase();
    dl->AddText(ImVec2(origin.x + 4, origin.y + 2), IM_COL32(220, 220, 220, 255), "ED / ES");
    for (auto [phase, tag] : {std::pair{events.endDiastole, "ED"}, std::pair{events.endSystole, "ES"}}) {
        if (!phase) continue;
        const float x = origin.x + labelWidth + float(*phase) * trackWidth;
        dl->AddLine(ImVec2(x, origin.y + 2), ImVec2(x, origin.y + size.y - 2), IM_COL32(255, 196, 40, 200), 1.0f);
        dl->AddText(ImVec2(std::min(x + 2, origin.x + width - 18), origin.y + 2), IM_COL32(255, 196, 40, 255), tag);
    }
    for (std::size_t i = 0; i + 1 < rows; ++i) {
        ModalityFields f = fieldsOf(s.scene, i);
        const float y0 = origin.y + 2 + rowHeight * float(i + 1), y1 = y0 + rowHeight - 3;
        dl->PushClipRect(ImVec2(origin.x, y0), ImVec2(origin.x + labelWidth - 4, y1 + 3), true);  // names over 40 %
        dl->AddText(ImVec2(origin.x + 4, y0), *f.visible ? IM_COL32(220, 220, 220, 255) : IM_COL32(120, 120, 120, 255),
                    f.name->c_str());
        dl->PopClipRect();
        if (!f.sequence) continue;  // a live plane before its first frame
        const auto& phases = f.sequence->framePhases;
        const std::size_t current = fusion::nearestFrame(phases, phi);
        for (std::size_t k = 0; k < phases.size(); ++k) {
            const float x = origin.x + labelWidth + float(phases[k]) * trackWidth;
            // A frame the file did not give (a 4D file cut short): a red cross, never a tick.
            if (f.sequence->frameMissing(k)) {
                const ImU32 red = IM_COL32(235, 70, 70, 255);
                dl->AddLine(ImVec2(x - 3, y0 + 1), ImVec2(x + 3, y1 - 1), red, k == current ? 2.5f : 1.5f);
                dl->AddLine(ImVec2(x + 3, y0 + 1), ImVec2(x - 3, y1 - 1), red, k == current ? 2.5f : 1.5f);
                continue;
            }
            dl->AddLine(ImVec2(x, y0), ImVec2(x, y1), k == current ? IM_COL32(255, 210, 60, 255) : IM_COL32(120, 160, 220, 255),
                        k == current ? 3.0f : 1.0f);
        }
        if (const auto r = markedRPeakPhase(s, i))  // the R peaks the user marked (Adjustment.h)
            dl->AddText(ImVec2(origin.x + labelWidth + float(*r) * trackWidth + 2, y0 - 2), IM_COL32(255, 90, 90, 255), "R");
    }
    const float cursor = origin.x + labelWidth + float(phi) * trackWidth;
    dl->AddLine(ImVec2(cursor, origin.y), ImVec2(cursor, origin.y + size.y), IM_COL32(255, 80, 80, 255), 2.0f);
    ImGui::InvisibleButton("##timeline", size);
    if (ImGui::IsItemActive()) {
        const float x = ImGui::GetIO().MousePos.x - origin.x - labelWidth;
        scrubPhase(s, std::clamp(double(x / trackWidth), 0.0, 0.99999));
    }
    ImGui::TextDisabled("timeline: each tick is a frame; click or drag to scrub");
    for (std::size_t i = 0; i + 1 < rows; ++i)
        if (const fusion::VolumeSequence* q = fieldsOf(s.scene, i).sequence; q && !q->missingFrames.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.92f, 0.3f, 0.3f, 1.0f));
            ImGui::TextWrapped("%s: %zu of %zu frames not in the file (red crosses), never drawn", fieldsOf(s.scene, i).name->c_str(),
                               q->missingFrames.size(), q->frameCount());
            ImGui::PopStyleColor();
        }
}

}  // namespace phasecast::app
