#include "viewer/ViewerUiQuality.h"

#include "fusion/Clipping.h"
#include "fusion/DefaultScene.h"
#include "io/scene/TransferFunctionFile.h"

#include <imgui.h>

#include <algorithm>

namespace phasecast::app {

void drawVolumeQuality(ViewerState& s, std::size_t layer) {
    fusion::VolumeLayer& v = s.scene.volumes[layer];
    fusion::TransferFunction& tf = v.transferFunction;
    const auto [dataLo, dataHi] = v.sequence->valueRange();
    float wl[2] = {float(tf.window()), float(tf.level())};
    if (ImGui::DragFloat2("TF window / level", wl, float(std::max(dataHi - dataLo, 1.0) / 300.0)))
        tf = tf.withWindow(std::max(double(wl[0]), 1e-6 * std::max(dataHi - dataLo, 1.0)), wl[1]);
    if (ImGui::Button("window from histogram")) {
        const auto [lo, hi] = fusion::presetWindow("cardiac-mr", *v.sequence);  // 1st to 99.5th percentile
        tf = tf.withWindow(hi - lo, 0.5 * (lo + hi));
    }

    ImGui::InputText("TF file", s.form.transferFunctionFile, sizeof s.form.transferFunctionFile);
    if (ImGui::Button("Save TF"))
        guarded(s, [&] {
            io::writeTransferFunctionFile(tf, s.form.transferFunctionFile, s.form.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
            s.report(std::string("saved the transfer function to ") + s.form.transferFunctionFile);
        });
    ImGui::SameLine();
    if (ImGui::Button("Load TF"))
        guarded(s, [&] {
            tf = io::readTransferFunctionFile(s.form.transferFunctionFile);
            s.selectedPoint = 0;
            s.report(std::string("loaded the transfer function ") + s.form.transferFunctionFile);
        });

    fusion::Shading& sh = v.shading;
    ImGui::Checkbox("gradient shading (headlight)", &sh.enabled);
    if (sh.enabled) {
        float k[4] = {float(sh.ambient), float(sh.diffuse), float(sh.specular), float(sh.shininess)};
        if (ImGui::SliderFloat("ambient", &k[0], 0.0f, 1.0f)) sh.ambient = k[0];
        if (ImGui::SliderFloat("diffuse", &k[1], 0.0f, 1.0f)) sh.diffuse = k[1];
        if (ImGui::SliderFloat("specular", &k[2], 0.0f, 1.0f)) sh.specular = k[2];
        if (ImGui::SliderFloat("shininess", &k[3], 1.0f, 128.0f, "%.0f")) sh.shininess = k[3];
    }
}

void drawLayerClipping(ViewerState& s, const ModalityRef& m) {
    fusion::LayerClipping& c = m.plane ? s.scene.planes[m.index].clipping : s.scene.volumes[m.index].clipping;
    if (!m.plane && !s.scene.planes.empty()) {
        static int along = 0;
        along = std::clamp(along, 0, int(s.scene.planes.size()) - 1);
        if (ImGui::BeginCombo("cut open along", s.scene.planes[std::size_t(along)].name.c_str())) {
            for (int i = 0; i < int(s.scene.planes.size()); ++i)
                if (ImGui::Selectable(s.scene.planes[std::size_t(i)].name.c_str(), i == along)) along = i;
            ImGui::EndCombo();
        }
        ImGui::SameLine();
        if (ImGui::Button("cut"))
            guarded(s, [&] {
                c.planes = {fusion::clipAlongPlane(s.scene, std::size_t(along), s.clock.phase(), s.scene.camera.eye)};
            });
    }
    for (std::size_t i = 0; i < c.planes.size(); ++i) {
        ImGui::PushID(int(i) + 1000);
        ImGui::Checkbox("own clip plane", &c.planes[i].enabled);
        ImGui::SameLine();
        if (ImGui::Button("flip")) c.planes[i].normal = -c.planes[i].normal;
        ImGui::SameLine();
        const bool remove = ImGui::Button("remove");
        ImGui::PopID();
        if (remove) {
            c.planes.erase(c.planes.begin() + std::ptrdiff_t(i));
            break;
        }
    }
}

void drawRenderMode(ViewerState& s) {
    int mode = int(s.scene.render.mode);
    if (ImGui::Combo("3D render mode", &mode, "composite\0MIP (maximum)\0MinIP (minimum)\0"))
        s.scene.render.mode = fusion::RenderMode(mode);
}

}  // namespace phasecast::app
