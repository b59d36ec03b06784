// The camera panel: standard anatomical views, reset, field of view; the clip plane and the crop
// box, numerically (they also move in the view: Ctrl+drag, Page Up/Down, C, B).
#include "viewer/ViewerState.h"
#include "viewer/ViewerUiQuality.h"

#include <imgui.h>

namespace phasecast::app {

namespace {
bool dragVector(const char* label, dvec3& v, float speed) {
    float f[3] = {float(v.x), float(v.y), float(v.z)};
    if (!ImGui::DragFloat3(label, f, speed, 0.0f, 0.0f, "%.1f")) return false;
    v = dvec3(f[0], f[1], f[2]);
    return true;
}
}  // namespace

void drawCameraPanel(ViewerState& s) {
    for (int v = 0; v < 6; ++v) {
        if (v % 3) ImGui::SameLine();
        if (ImGui::Button(fusion::anatomicalViewName(fusion::AnatomicalView(v)), ImVec2(100, 0)))
            applyStandardView(s, fusion::AnatomicalView(v));
    }
    if (ImGui::Button("Reset camera (R)")) s.scene.camera = s.home;
    float fov = float(s.scene.camera.fovYDegrees);
    if (ImGui::SliderFloat("field of view", &fov, 10.0f, 100.0f, "%.0f deg")) s.scene.camera.fovYDegrees = fov;
    dragVector("eye", s.scene.camera.eye, 1.0f);
    dragVector("target", s.scene.camera.target, 1.0f);
    drawRenderMode(s);

    const auto [lo, hi] = s.scene.worldBounds();
    const float speed = float(glm::length(hi - lo) / 400.0);
    ImGui::Separator();
    if (s.scene.clipPlanes.empty()) {
        if (ImGui::Button("Add a clip plane facing the view (C)")) moveClipPlane(s, 0);
    } else {
        fusion::ClipPlane& c = s.scene.clipPlanes[0];
        ImGui::Checkbox("clip plane", &c.enabled);
        ImGui::SameLine();
        if (ImGui::Button("face the view")) c.normal = s.scene.camera.rayBasis(1.0).forward;
        ImGui::SameLine();
        if (ImGui::Button("remove")) s.scene.clipPlanes.erase(s.scene.clipPlanes.begin());
        else {
            dragVector("point (mm)", c.point, speed);
            if (dragVector("normal", c.normal, 0.01f) && glm::length(c.normal) < 1e-6) c.normal = {1, 0, 0};
            float offset = 0.0f;
            if (ImGui::DragFloat("move along normal", &offset, speed, 0, 0, "drag")) moveClipPlane(s, offset);
        }
    }
    ImGui::Separator();
    fusion::CropBox& b = s.scene.cropBox;
    if (ImGui::Checkbox("crop box (B)", &b.enabled) && b.enabled && b.hi.x > 1e8) b = {lo, hi, true};
    if (b.enabled) {
        dragVector("low corner", b.lo, speed);
        dragVector("high corner", b.hi, speed);
        b.hi = glm::max(b.hi, b.lo);
        if (ImGui::Button("fit to the data")) b = {lo, hi, true};
    }
}

}  // namespace phasecast::app
