// The docked panel layout (side panel and status bar beside the view), the loading panel, the
// help section, and the check that no panel's text is cut off.
#include "viewer/Modality.h"
#include "viewer/Script.h"
#include "viewer/ViewerState.h"

#include "SceneLoading.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phasecast::app {

namespace {
// Framebuffer pixels to ImGui's window coordinates (they differ on high-DPI screens).
float toUi(float pixels) { return pixels / std::max(ImGui::GetIO().DisplayFramebufferScale.x, 1.0f); }

std::string statusText(const ViewerState& s) {
    char head[128];
    std::snprintf(head, sizeof head, "%6.1f ms/frame (%5.1f fps)  phase %.3f  %s", s.frameMs, s.frameMs > 0 ? 1000.0 / s.frameMs : 0.0,
                  s.clock.phase(), s.clock.playing() ? "playing" : "paused");
    return head;
}

// The status bar: frame time, phase, what happened last; as tall as its wrapped text.
void drawStatusBar(ViewerState& s, const ImGuiViewport* vp) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width = vp->WorkSize.x;
    std::string text = statusText(s);
    if (s.landmarks.mode != Landmarking::Mode::Off)
        text += std::string("   LANDMARKS: click the ") + (s.landmarks.mode == Landmarking::Mode::Reference ? "reference volume" : "modality");
    if (s.measuring.active)
        text += std::string("   MEASURE ") + (s.measuring.kind == fusion::MeasurementKind::Angle ? "angle " : "distance ") + s.measuring.name +
                ": click point " + std::to_string(s.measuring.points.size() + 1) + " of " +
                std::to_string(fusion::measurementPointCount(s.measuring.kind));
    const float wrap = width - 2 * style.WindowPadding.x;
    float height = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap).y;
    if (!s.status.text.empty()) height += style.ItemSpacing.y + ImGui::CalcTextSize(s.status.text.c_str(), nullptr, false, wrap).y;
    height += 2 * style.WindowPadding.y;
    s.statusHeight = height * std::max(ImGui::GetIO().DisplayFramebufferScale.y, 1.0f);
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, vp->WorkPos.y + vp->WorkSize.y - height));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    ImGui::Begin("status bar", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoBringToFrontOnFocus);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(text.c_str());
    if (!s.status.text.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, s.status.error ? ImVec4(1, 0.4f, 0.4f, 1) : ImVec4(0.7f, 0.9f, 0.7f, 1));
        ImGui::TextUnformatted(s.status.text.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::PopTextWrapPos();
    ImGui::End();
}
}  // namespace

void drawPanels(ViewerState& s) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    drawStatusBar(s, vp);
    // The side panel is docked on the left, from the top to the status bar: the view is
    // marched into the rest of the window (ViewerState::dockedViewRect), so no panel covers it.
    const ivec2 fb = s.framebufferSize();
    const render::ViewRect view = s.dockedViewRect(fb);
    ImGui::SetNextWindowPos(vp->WorkPos);
    ImGui::SetNextWindowSize(ImVec2(toUi(float(s.sidePanelWidth(fb))), toUi(float(fb.y - view.origin.y))));
    ImGui::SetNextWindowBgAlpha(1.0f);
    if (ImGui::Begin("phasecast", nullptr,
                     ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus)) {
        ImGui::PushItemWidth(-150);  // room for the labels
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
        if (header("Calibration: scale, fan", "calibration", false)) drawCalibrationPanel(s);
        if (header("Measurements (D)", "measurements", false)) drawMeasurementsPanel(s);
        if (s.movie) ImGui::EndDisabled();
        if (header("Export and session", "export", bool(s.movie))) drawExportPanel(s);
        s.openPanel.clear();
        ImGui::SetNextItemOpen(s.showHelp, ImGuiCond_Always);
        s.showHelp = ImGui::CollapsingHeader("Keyboard shortcuts (H)");
        if (s.showHelp) drawHelpSection(s);
        ImGui::PopItemWidth();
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
            s.loader = SceneLoader::open(file);
        }
        ImGui::SameLine();
        if (ImGui::Button("Open the demo"))
            s.loader = std::make_unique<SceneLoader>([](const io::Progress& p) { return demoScene({}, p); }, std::filesystem::path());
    }
    ImGui::End();
}

void drawHelpSection(ViewerState& s) {
    if (s.scrollToHelp) {
        ImGui::SetScrollHereY(0.0f);
        s.scrollToHelp = false;
    }
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
        ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthStretch, 0.42f);
        ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthStretch, 0.58f);
        for (const Shortcut& k : shortcuts()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextWrapped("%s", k.keys);
            ImGui::TableNextColumn();
            ImGui::TextWrapped("%s", k.action);
        }
        ImGui::EndTable();
    }
    if (ImGui::TreeNode("Scripted actions (--script)")) {
        ImGui::PushTextWrapPos(0.0f);
        for (const std::string& line : scriptCommandHelp()) ImGui::TextUnformatted(line.c_str());
        ImGui::PopTextWrapPos();
        ImGui::TreePop();
    }
}

std::vector<std::string> textCutOff() {
    // A window's content wider than its content region is clipped at its edge (ImGui keeps
    // the widest item of the frame in ContentSize); without a scroll bar, taller is clipped too.
    std::vector<std::string> out;
    const ImGuiContext& g = *ImGui::GetCurrentContext();
    for (const ImGuiWindow* w : g.Windows) {
        if (!w->WasActive || w->Hidden || (w->Flags & ImGuiWindowFlags_ChildWindow)) continue;
        const float haveX = w->ContentRegionRect.GetWidth(), haveY = w->ContentRegionRect.GetHeight();
        char text[200];
        if (w->ContentSize.x > haveX + 1.0f) {
            std::snprintf(text, sizeof text, "%s: needs %.0f px of width, has %.0f", w->Name, w->ContentSize.x, haveX);
            out.push_back(text);
        }
        if ((w->Flags & ImGuiWindowFlags_NoScrollbar) && w->ContentSize.y > haveY + 1.0f) {
            std::snprintf(text, sizeof text, "%s: needs %.0f px of height, has %.0f", w->Name, w->ContentSize.y, haveY);
            out.push_back(text);
        }
    }
    return out;
}

}  // namespace phasecast::app
