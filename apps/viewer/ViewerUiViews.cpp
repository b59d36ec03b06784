// The views panel: the layout and the view of each slot (with its zoom), the world cursor, and
// each layer's slice style (window/level and colour map for volumes; opacity and overlay mode
// for every layer above the reference MR). Clicks and the wheel in slice views move the cursor
// too (Input.cpp).
#include "viewer/ColourMapItems.h"
#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

#include <imgui.h>

#include <string>
#include <vector>

namespace phasecast::app {

namespace {

// The views a slot can show in this scene: 3d, one plane view per plane, the slices.
std::vector<fusion::ViewSpec> availableViews(const fusion::Scene& scene) {
    std::vector<fusion::ViewSpec> v{{fusion::ViewKind::ThreeD, 0}};
    for (std::size_t i = 0; i < scene.planes.size(); ++i) v.push_back({fusion::ViewKind::Plane, int(i)});
    for (fusion::ViewKind k : {fusion::ViewKind::Axial, fusion::ViewKind::Coronal, fusion::ViewKind::Sagittal,
                               fusion::ViewKind::Oblique, fusion::ViewKind::Acquired})
        v.push_back({k, 0});
    return v;
}

void drawSlots(ViewerState& s) {
    fusion::Workspace& w = s.scene.workspace;
    std::vector<fusion::ViewState> slots = fusion::slotViews(w, s.scene.planes.size());
    const std::vector<fusion::ViewSpec> choices = availableViews(s.scene);
    bool changed = false;
    for (std::size_t i = 0; i < slots.size(); ++i) {
        ImGui::PushID(int(i));
        const std::string current = slots[i].spec.name();
        ImGui::SetNextItemWidth(140);
        if (ImGui::BeginCombo(("view " + std::to_string(i + 1)).c_str(), current.c_str())) {
            for (const fusion::ViewSpec& c : choices)
                if (ImGui::Selectable(c.name().c_str(), c == slots[i].spec)) {
                    slots[i].spec = c;
                    changed = true;
                }
            ImGui::EndCombo();
        }
        if (slots[i].spec.isSlice()) {
            ImGui::SameLine();
            float zoom = float(slots[i].zoom);
            ImGui::SetNextItemWidth(120);
            if (ImGui::SliderFloat("zoom", &zoom, 0.25f, 8.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) {
                slots[i].zoom = zoom;
                changed = true;
            }
        }
        if (slots[i].spec.kind == fusion::ViewKind::Oblique) {
            const dvec3 n = slots[i].obliqueNormal;
            float f[3] = {float(n.x), float(n.y), float(n.z)};
            if (ImGui::DragFloat3("oblique normal", f, 0.01f, -1.0f, 1.0f, "%.2f") && glm::length(glm::vec3(f[0], f[1], f[2])) > 1e-3f) {
                slots[i].obliqueNormal = glm::normalize(dvec3(f[0], f[1], f[2]));
                changed = true;
            }
        }
        ImGui::PopID();
    }
    if (changed) w.views = slots;
}

void drawStyle(fusion::LayerSliceStyle& style, bool volume, bool reference) {
    if (volume) {
        bool automatic = style.window <= 0.0;
        if (ImGui::Checkbox("automatic window", &automatic)) style.window = automatic ? 0.0 : 1.0;
        if (!automatic) {
            float wl[2] = {float(style.window), float(style.level)};
            if (ImGui::DragFloat2("window / level", wl, 1.0f)) style.window = std::max(1e-3f, wl[0]), style.level = wl[1];
        }
        int map = int(style.colorMap);
        if (ImGui::Combo("colour map", &map, colourMapComboItems())) style.colorMap = fusion::ColorMap(map);
    }
    if (reference) return;  // nothing below the reference volume to go over
    int mode = int(style.mode);
    if (ImGui::Combo("overlay", &mode, "blend\0checkerboard\0fusion\0edges\0swipe\0flicker\0")) style.mode = fusion::OverlayMode(mode);
    float opacity = float(style.opacity);
    if (ImGui::SliderFloat("opacity##style", &opacity, 0.0f, 1.0f)) style.opacity = opacity;
    float param = 0.0f;
    switch (style.mode) {
    case fusion::OverlayMode::Checkerboard:
        param = float(style.checkerMm);
        if (ImGui::SliderFloat("square (mm)", &param, 1.0f, 50.0f, "%.1f")) style.checkerMm = param;
        break;
    case fusion::OverlayMode::Swipe:
        param = float(style.swipe);
        if (ImGui::SliderFloat("swipe", &param, 0.0f, 1.0f)) style.swipe = param;
        break;
    case fusion::OverlayMode::Flicker:
        param = float(style.flickerHz);
        if (ImGui::SliderFloat("flicker (Hz)", &param, 0.1f, 10.0f, "%.1f")) style.flickerHz = param;
        break;
    default: break;
    }
}

}  // namespace

void drawViewsPanel(ViewerState& s) {
    fusion::Workspace& w = s.scene.workspace;
    int layout = int(w.layout);
    if (ImGui::Combo("layout (V)", &layout, "1\0" "1x2\0" "2x2\0" "1+3\0" "plane\0" "cardiac\0")) {
        setLayout(s, fusion::LayoutKind(layout));
    }
    drawSlots(s);
    fusion::WorldCursor cursor = w.cursor.value_or(fusion::centredCursor(s.scene));
    float c[3] = {float(cursor.world.x), float(cursor.world.y), float(cursor.world.z)};
    if (ImGui::DragFloat3("cursor (mm)", c, 0.5f, 0.0f, 0.0f, "%.1f")) w.cursor = fusion::WorldCursor{{c[0], c[1], c[2]}};
    ImGui::Checkbox("crosshair", &w.crosshair);
    ImGui::SameLine();
    ImGui::Checkbox("plane lines", &w.intersectionLines);
    ImGui::Separator();
    ImGui::TextUnformatted("Slice styles (slice and plane views)");
    for (std::size_t m = 0; m < modalityCount(s.scene); ++m) {
        const ModalityRef ref = modalityAt(s.scene, m);
        const std::string& name = ref.plane ? s.scene.planes[ref.index].name : s.scene.volumes[ref.index].name;
        ImGui::PushID(int(m));
        if (ImGui::TreeNode(name.empty() ? "(unnamed)" : name.c_str())) {
            drawStyle(ref.plane ? fusion::editPlaneStyle(w, ref.index) : fusion::editVolumeStyle(w, ref.index), !ref.plane,
                      !ref.plane && ref.index == 0);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
}

}  // namespace phasecast::app
