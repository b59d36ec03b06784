// The modalities panel: visibility, opacity, temporal interpolation and the frame shown for
// each modality; a transfer-function editor over the volume's histogram; window/level and the
// colour map of planes.
#include "viewer/ColourMapItems.h"
#include "viewer/LiveStreams.h"
#include "viewer/Modality.h"
#include "viewer/ViewerState.h"
#include "viewer/ViewerUiQuality.h"

#include "fusion/DefaultScene.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace phasecast::app {

namespace {

// Where a plane its file does not place lies: a standard echo view, centred on the cursor
// (fusion/PlanePlacement.h). Tracked planes and planes with their own geometry have no choice.
void drawEchoViewChoice(ViewerState& s, std::size_t plane, const fusion::PlaneLayer& p) {
    const auto chosen = s.adjust.echoViews.find(plane);
    if (p.tracking.enabled || p.worldFromImage.size() > 1 || !p.images || !fusion::unplacedGeometry(p.images->geometry)) return;
    if (liveStreamOf(s, plane)) return;  // posed by its messages
    static const char* labels[] = {"acquired MR slice plane", "parasternal short axis", "parasternal long axis",
                                   "apical 4-chamber", "apical 2-chamber"};
    int view = chosen != s.adjust.echoViews.end() ? int(chosen->second) : -1;
    ImGui::SetNextItemWidth(190);
    if (ImGui::Combo("echo view", &view, labels, IM_ARRAYSIZE(labels)) && view >= 0)
        guarded(s, [&] { setEchoView(s, s.selected, fusion::EchoView(view)); });
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("lays the plane out in this view from the MR's axes, centred on the cursor; refine with nudges, drags or landmarks");
}

// A live plane's stream: connect or disconnect, and what it does (the status line's words).
void drawLiveStream(ViewerState& s, std::size_t plane) {
    const LiveStream* l = liveStreamOf(s, plane);
    if (!l) return;
    const std::size_t index = std::size_t(l - s.live->streams.data());
    ImGui::TextDisabled("%s", s.scene.planes[plane].source.c_str());
    if (ImGui::Button(l->receiver ? "disconnect" : "connect")) guarded(s, [&] { setLiveConnected(s, index, !l->receiver); });
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(describeLiveStream(s, *l).c_str());
    ImGui::PopTextWrapPos();
}

constexpr int HistogramBins = 128;

// log(1 + count) per bin over the data's value range, frame 0, normalized to 1.
const std::vector<float>& histogramOf(ViewerState& s, const fusion::VolumeSequence& seq) {
    auto it = s.histograms.find(&seq);
    if (it != s.histograms.end()) return it->second;
    std::vector<float> bins(HistogramBins, 0.0f);
    const auto [lo, hi] = seq.valueRange();
    const std::size_t n = seq.geometry.voxelCount();
    const std::size_t stride = std::max<std::size_t>(1, n / 2000000);  // a sample of big volumes
    for (std::size_t i = 0; i < n; i += stride) {
        const double v = seq.value(0, i);
        const int b = std::clamp(int((v - lo) / std::max(hi - lo, 1e-12) * HistogramBins), 0, HistogramBins - 1);
        bins[b] += 1.0f;
    }
    float top = 0.0f;
    for (float& b : bins) top = std::max(top, b = std::log1p(b));
    for (float& b : bins) b /= std::max(top, 1.0f);
    return s.histograms[&seq] = std::move(bins);
}

ImU32 colourOf(const glm::dvec4& c, float alpha = 1.0f) {
    return ImGui::ColorConvertFloat4ToU32(ImVec4(float(c.r), float(c.g), float(c.b), alpha));
}

// Counted from 1, as the annotations and ACDC's Info.cfg count ("frame 5 / 12").
const char* frameText(const fusion::SceneFrame& frame, const ModalityRef& m, std::size_t count, char* buf, std::size_t n) {
    for (const auto& v : frame.volumes)
        if (!m.plane && v.layer == m.index) {
            std::snprintf(buf, n, "frame %zu / %zu%s", v.frames.a + 1, count, v.frames.weight > 0 ? " (blending)" : "");
            return buf;
        }
    for (const auto& p : frame.planes)
        if (m.plane && p.layer == m.index) {
            std::snprintf(buf, n, "frame %zu / %zu%s", p.frames.a + 1, count, p.frames.weight > 0 ? " (blending)" : "");
            return buf;
        }
    std::snprintf(buf, n, "%zu frames, hidden", count);
    return buf;
}

}  // namespace

void drawModalitiesPanel(ViewerState& s) {
    const fusion::SceneFrame frame = s.currentFrame();
    for (std::size_t i = 0; i < modalityCount(s.scene); ++i) {
        ImGui::PushID(int(i));
        ModalityFields f = fieldsOf(s.scene, i);
        const ModalityRef m = modalityAt(s.scene, i);
        char buf[64];
        ImGui::Checkbox("##visible", f.visible);
        ImGui::SameLine();
        if (ImGui::Selectable(f.name->c_str(), s.selected == i, 0, ImVec2(170, 0))) s.selected = i;
        ImGui::SameLine();
        const LiveStream* live = m.plane ? liveStreamOf(s, m.index) : nullptr;
        if (f.sequence)
            ImGui::TextDisabled("%s, %s", live ? "live plane" : m.plane ? "plane" : (i == 0 ? "reference" : "volume"),
                                frameText(frame, m, f.sequence->frameCount(), buf, sizeof buf));
        else
            ImGui::TextDisabled("live plane, no frame yet");
        ImGui::PopID();
    }
    ImGui::Separator();
    if (s.selected >= modalityCount(s.scene)) return;
    ModalityFields f = fieldsOf(s.scene, s.selected);
    const ModalityRef m = modalityAt(s.scene, s.selected);
    ImGui::Text("%s", f.name->c_str());
    float opacity = float(*f.opacity);
    if (ImGui::SliderFloat("opacity", &opacity, 0.0f, 1.0f)) *f.opacity = opacity;
    ImGui::Checkbox("temporal interpolation", f.interpolateTime);
    if (m.plane) drawLiveStream(s, m.index);
    if (m.plane && s.scene.planes[m.index].images) {
        fusion::PlaneLayer& p = s.scene.planes[m.index];
        const auto [lo, hi] = p.images->valueRange();
        float wl[2] = {float(p.window > 0 ? p.window : hi - lo), float(p.window > 0 ? p.level : 0.5 * (lo + hi))};
        if (ImGui::DragFloat2("window / level", wl, float(std::max(hi - lo, 1.0) / 200.0))) {
            p.window = std::max(1e-6f, wl[0]);
            p.level = wl[1];
        }
        if (ImGui::Button("full range")) p.window = p.level = 0.0;
        int map = int(p.colorMap);
        if (ImGui::Combo("colour map", &map, colourMapComboItems())) p.colorMap = fusion::ColorMap(map);
        drawEchoViewChoice(s, m.index, p);
    } else if (!m.plane) {
        drawTransferFunctionEditor(s, m.index);
        drawVolumeQuality(s, m.index);
    }
    drawLayerClipping(s, m);
}

void drawTransferFunctionEditor(ViewerState& s, std::size_t layer) {
    fusion::VolumeLayer& v = s.scene.volumes[layer];
    fusion::TransferFunction& tf = v.transferFunction;
    const auto [dataLo, dataHi] = v.sequence->valueRange();
    const double lo = std::min(dataLo, tf.lo()), hi = std::max(dataHi > dataLo ? dataHi : dataLo + 1, tf.hi());

    static int preset = -1;
    const auto names = fusion::TransferFunction::presetNames();
    if (ImGui::BeginCombo("preset", preset >= 0 && preset < int(names.size()) ? names[preset].c_str() : "choose...")) {
        for (int i = 0; i < int(names.size()); ++i)
            if (ImGui::Selectable(names[i].c_str(), i == preset)) {
                preset = i;
                const double unit = tf.unitDistanceMm;
                tf = fusion::presetForData(names[i], *v.sequence);  // windowed by the histogram
                tf.unitDistanceMm = unit;
                s.selectedPoint = 0;
            }
        ImGui::EndCombo();
    }

    // The canvas: histogram (gray), opacity curve coloured by the points, the points.
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 size(std::max(120.0f, ImGui::GetContentRegionAvail().x), 130.0f);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(25, 25, 30, 255));
    const auto& bins = histogramOf(s, *v.sequence);
    const auto xOf = [&](double value) { return origin.x + float((value - lo) / (hi - lo)) * size.x; };
    const auto yOf = [&](double alpha) { return origin.y + size.y - float(alpha) * size.y; };
    for (int b = 0; b < HistogramBins; ++b) {
        const double v0 = dataLo + (dataHi - dataLo) * b / HistogramBins, v1 = dataLo + (dataHi - dataLo) * (b + 1) / HistogramBins;
        dl->AddRectFilled(ImVec2(xOf(v0), yOf(bins[b])), ImVec2(xOf(v1), origin.y + size.y), IM_COL32(90, 90, 100, 255));
    }
    for (std::size_t i = 0; i + 1 < tf.points.size(); ++i) {
        const auto& a = tf.points[i];
        const auto& b = tf.points[i + 1];
        dl->AddLine(ImVec2(xOf(a.value), yOf(a.rgba.a)), ImVec2(xOf(b.value), yOf(b.rgba.a)), colourOf(0.5 * (a.rgba + b.rgba)), 2.0f);
    }
    ImGui::InvisibleButton("##tf", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const bool hovered = ImGui::IsItemHovered();
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const double mouseValue = lo + (mouse.x - origin.x) / size.x * (hi - lo);
    const double mouseAlpha = std::clamp(double(origin.y + size.y - mouse.y) / size.y, 0.0, 1.0);
    static int dragging = -1;
    int under = -1;
    for (std::size_t i = 0; i < tf.points.size(); ++i) {
        const ImVec2 p(xOf(tf.points[i].value), yOf(tf.points[i].rgba.a));
        const bool near = std::hypot(mouse.x - p.x, mouse.y - p.y) < 7.0f;
        if (near && hovered) under = int(i);
        dl->AddCircleFilled(p, 5.0f, colourOf(tf.points[i].rgba));
        dl->AddCircle(p, 6.0f, i == s.selectedPoint ? IM_COL32(255, 255, 0, 255) : IM_COL32(200, 200, 200, 255));
    }
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && under >= 0) {
        dragging = under;
        s.selectedPoint = std::size_t(under);
    }
    if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && under < 0) {
        glm::dvec4 c = tf.evaluate(mouseValue);
        c.a = mouseAlpha;
        tf.points.push_back({std::clamp(mouseValue, lo, hi), c});
        tf.sort();
        for (std::size_t i = 0; i < tf.points.size(); ++i)
            if (tf.points[i].value == std::clamp(mouseValue, lo, hi)) s.selectedPoint = i;
    }
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && under >= 0 && tf.points.size() > 2) {
        tf.points.erase(tf.points.begin() + under);
        s.selectedPoint = 0;
    }
    if (dragging >= 0 && ImGui::IsMouseDown(ImGuiMouseButton_Left) && dragging < int(tf.points.size())) {
        // Keep the order: a point moves between its neighbours.
        const double left = dragging > 0 ? tf.points[dragging - 1].value : lo;
        const double right = dragging + 1 < int(tf.points.size()) ? tf.points[dragging + 1].value : hi;
        tf.points[dragging].value = std::clamp(mouseValue, left, right);
        tf.points[dragging].rgba.a = mouseAlpha;
    } else {
        dragging = -1;
    }
    ImGui::TextDisabled("drag: move, double-click: add, right-click: delete");

    if (s.selectedPoint < tf.points.size()) {
        fusion::ControlPoint& p = tf.points[s.selectedPoint];
        float rgb[3] = {float(p.rgba.r), float(p.rgba.g), float(p.rgba.b)};
        if (ImGui::ColorEdit3("colour", rgb)) p.rgba = glm::dvec4(rgb[0], rgb[1], rgb[2], p.rgba.a);
        float alpha = float(p.rgba.a);
        if (ImGui::SliderFloat("point opacity", &alpha, 0.0f, 1.0f)) p.rgba.a = alpha;
        double value = p.value;
        if (ImGui::InputDouble("point value", &value, 0, 0, "%.2f")) {
            p.value = value;
            tf.sort();
        }
    }
    float unit = float(tf.unitDistanceMm);
    if (ImGui::DragFloat("unit distance (mm)", &unit, 0.05f, 0.01f, 100.0f)) tf.unitDistanceMm = std::max(0.01f, unit);
}

}  // namespace phasecast::app
