// The panel layout, the status bar, the loading and help panels and the orientation marker.
#include "viewer/Modality.h"
#include "viewer/Script.h"
#include "viewer/ViewerState.h"

#include "SceneLoading.h"

#include <imgui.h>

#include <cmath>

namespace phasecast::app {

void drawPanels(ViewerState& s) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + 8, vp->WorkPos.y + 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(450, vp->WorkSize.y - 56), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin("phasecast")) {
        ImGui::PushItemWidth(-160);  // room for the labels
        if (s.movie) ImGui::BeginDisabled();  // the export renders a frozen copy; no edits meanwhile
        // A panel the script opens (for documentation pictures) opens alone.
        const auto header = [&](const char* label, const char* key, bool open) {
            if (!s.openPanel.empty()) ImGui::SetNextItemOpen(s.openPanel == key);
            return ImGui::CollapsingHeader(label, open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
        };
        if (header("Modalities", "modalities", true)) drawModalitiesPanel(s);
        if (header("Playback", "playback", true)) drawPlaybackPanel(s);
        if (header("Camera, clip plane, crop box", "camera", false)) drawCameraPanel(s);
        if (header("Views and overlays", "views", false)) drawViewsPanel(s);
        if (header("Registration", "registration", false)) drawRegistrationPanel(s);
        if (s.movie) ImGui::EndDisabled();
        if (header("Export and session", "export", bool(s.movie))) drawExportPanel(s);
        s.openPanel.clear();
        if (ImGui::Button("Keyboard shortcuts (H)")) s.showHelp = !s.showHelp;
        ImGui::PopItemWidth();
    }
    ImGui::End();

    // Status bar: frame time, phase, what happened last.
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, vp->WorkPos.y + vp->WorkSize.y - 30));
    ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x, 30));
    ImGui::SetNextWindowBgAlpha(0.7f);
    ImGui::Begin("##status", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
    ImGui::Text("%6.1f ms/frame (%5.1f fps)  phase %.3f  %s", s.frameMs, s.frameMs > 0 ? 1000.0 / s.frameMs : 0.0,
                s.clock.phase(), s.clock.playing() ? "playing" : "paused");
    if (s.landmarks.mode != Landmarking::Mode::Off) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "  LANDMARKS: click the %s",
                           s.landmarks.mode == Landmarking::Mode::Reference ? "reference volume" : "modality");
    }
    if (!s.status.text.empty()) {
        ImGui::SameLine();
        ImGui::TextColored(s.status.error ? ImVec4(1, 0.4f, 0.4f, 1) : ImVec4(0.7f, 0.9f, 0.7f, 1), "  %s", s.status.text.c_str());
    }
    ImGui::End();
}

void drawLoadingPanel(ViewerState& s) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.4f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::Begin("Open", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
    if (s.loader) {
        ImGui::Text("reading %s", s.loader->path().empty() ? "the demo" : s.loader->path().string().c_str());
        ImGui::ProgressBar(float(s.loader->fraction()), ImVec2(420, 0));
        ImGui::TextUnformatted(s.loader->label().c_str());
    } else {
        ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "Could not open the scene:");
        ImGui::PushTextWrapPos(560);
        ImGui::TextUnformatted(s.status.text.c_str());
        ImGui::PopTextWrapPos();
        ImGui::InputText("file", s.form.openFile, sizeof s.form.openFile);
        if (ImGui::Button("Open")) {
            const std::filesystem::path file = s.form.openFile;
            s.loader = std::make_unique<SceneLoader>([file](const io::Progress& p) { return loadScene(file, p); }, file);
        }
        ImGui::SameLine();
        if (ImGui::Button("Open the demo"))
            s.loader = std::make_unique<SceneLoader>([](const io::Progress& p) { return demoScene({}, p); }, std::filesystem::path());
    }
    ImGui::End();
}

void drawHelpPanel(ViewerState& s) {
    ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Keyboard shortcuts", &s.showHelp)) {
        if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
            for (const Shortcut& k : shortcuts()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(k.keys);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(k.action);
            }
            ImGui::EndTable();
        }
        if (ImGui::TreeNode("Scripted actions (--script)")) {
            for (const std::string& line : scriptCommandHelp()) ImGui::TextUnformatted(line.c_str());
            ImGui::TreePop();
        }
    }
    ImGui::End();
}

void drawOrientationMarker(ViewerState& s) {
    // The patient axes (LPS: +x left, +y posterior, +z superior) as the camera sees them, in
    // the bottom-right corner; in the window only, never in captures or exports.
    const fusion::RayBasis b = s.scene.camera.rayBasis(1.0);
    const dvec3 right = glm::normalize(b.rightStep), up = glm::normalize(b.upStep);
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float r = 42.0f;
    const ImVec2 c(vp->WorkPos.x + vp->WorkSize.x - r - 24, vp->WorkPos.y + vp->WorkSize.y - r - 52);
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    dl->AddCircleFilled(c, r + 14, IM_COL32(0, 0, 0, 110));
    struct Axis { dvec3 dir; const char* pos; const char* neg; ImU32 colour; };
    const Axis axes[3] = {{{1, 0, 0}, "L", "R", IM_COL32(235, 80, 80, 255)},
                          {{0, 1, 0}, "P", "A", IM_COL32(90, 220, 90, 255)},
                          {{0, 0, 1}, "S", "I", IM_COL32(100, 150, 255, 255)}};
    for (const Axis& a : axes) {
        const ImVec2 tip(c.x + r * float(glm::dot(a.dir, right)), c.y - r * float(glm::dot(a.dir, up)));
        const ImVec2 tail(2 * c.x - tip.x, 2 * c.y - tip.y);
        dl->AddLine(tail, tip, a.colour, 2.0f);
        dl->AddText(ImVec2(tip.x - 4, tip.y - 7), a.colour, a.pos);
        dl->AddText(ImVec2(tail.x - 4, tail.y - 7), (a.colour & 0x00FFFFFF) | 0x90000000, a.neg);
    }
}

}  // namespace phasecast::app
