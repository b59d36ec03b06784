#include "annotations/Annotator.h"

#include "annotations/LandmarkDrawing.h"
#include "annotations/MeasurementDrawing.h"
#include "render/CurrentContext.h"
#include "render/GlContext.h"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>

namespace phasecast::annotations {

namespace {

// Makes the annotator's ImGui context current for a scope, then gives the previous one back
// (the viewer's own interface lives in another context).
class ContextScope {
public:
    explicit ContextScope(ImGuiContext* c) : previous_(ImGui::GetCurrentContext()) { ImGui::SetCurrentContext(c); }
    ~ContextScope() { ImGui::SetCurrentContext(previous_); }
    ContextScope(const ContextScope&) = delete;
    ContextScope& operator=(const ContextScope&) = delete;

private:
    ImGuiContext* previous_;
};

// Translucent, so that a slice view filling its box shows its anatomy through the annotations
// (issue 22); the text keeps its contrast by a dark shadow of its own (shadowedText).
constexpr ImU32 Backdrop = IM_COL32(0, 0, 0, 90);
constexpr ImU32 Shadow = IM_COL32(0, 0, 0, 220);
constexpr ImU32 Text = IM_COL32(240, 240, 240, 255);
constexpr ImU32 Faint = IM_COL32(200, 200, 200, 190);
constexpr ImU32 TagFill = IM_COL32(255, 196, 40, 255);
constexpr ImU32 TagText = IM_COL32(20, 20, 20, 255);

ImVec2 topLeft(const Box& b) { return ImVec2(float(b.x), float(b.y)); }
ImVec2 bottomRight(const Box& b) { return ImVec2(float(b.x + b.w), float(b.y + b.h)); }

// Text with a one-pixel dark shadow below and right of it: readable over bright tissue through
// the translucent backdrop.
void shadowedText(ImDrawList& dl, ImFont* font, float size, ImVec2 at, ImU32 colour, const char* text) {
    const float d = std::max(1.0f, std::round(size / 14.0f));
    dl.AddText(font, size, ImVec2(at.x + d, at.y + d), Shadow, text);
    dl.AddText(font, size, at, colour, text);
}

// Everything an element draws stays inside its box.
void pushClip(ImDrawList& dl, const Box& b) { dl.PushClipRect(topLeft(b), bottomRight(b), true); }

void drawTiming(ImDrawList& dl, const AnnotationLayout& l, ImFont* font) {
    if (l.timing.empty()) return;
    pushClip(dl, l.timing);
    if (!l.overContent(l.timing)) dl.AddRectFilled(topLeft(l.timing), bottomRight(l.timing), Backdrop, 0.3f * font->FontSize);
    const float pad = std::round(0.4f * font->FontSize), line = std::round(1.2f * font->FontSize);
    for (std::size_t i = 0; i < l.timingLines.size(); ++i)
        shadowedText(dl, font, font->FontSize, ImVec2(l.timing.x + pad, l.timing.y + pad + line * float(i)), i == 0 ? Text : Faint,
                   l.timingLines[i].c_str());
    dl.PopClipRect();
}

void drawTag(ImDrawList& dl, const AnnotationLayout& l, ImFont* big, fusion::CardiacEvent event) {
    if (event == fusion::CardiacEvent::None) return;
    pushClip(dl, l.tag);
    // Over a slice's data the tag's fill is see-through (its letters stay dark on amber).
    dl.AddRectFilled(topLeft(l.tag), bottomRight(l.tag), l.overContent(l.tag) ? (TagFill & 0x00FFFFFF) | 0xB0000000 : TagFill,
                     0.2f * big->FontSize);
    const char* tag = fusion::cardiacEventTag(event);
    const ImVec2 size = big->CalcTextSizeA(big->FontSize, 1e9f, 0.0f, tag);
    dl.AddText(big, big->FontSize, ImVec2(l.tag.x + 0.5f * (l.tag.w - size.x), l.tag.y + 0.5f * (l.tag.h - size.y)), TagText, tag);
    dl.PopClipRect();
}

void drawMarker(ImDrawList& dl, const AnnotationLayout& l, ImFont* font, const ViewAnnotations& a) {
    pushClip(dl, l.marker);
    const ImVec2 c(l.marker.x + 0.5f * l.marker.w, l.marker.y + 0.5f * l.marker.h);
    const float half = 0.5f * float(l.marker.w), r = half - 1.15f * font->FontSize;
    if (!l.overContent(l.marker)) dl.AddCircleFilled(c, half - 1.0f, Backdrop, 48);
    std::array<MarkerAxis, 3> axes = orientationAxes(a);
    const ImU32 colours[3] = {IM_COL32(240, 90, 90, 255), IM_COL32(90, 220, 90, 255), IM_COL32(110, 160, 255, 255)};
    int order[3] = {0, 1, 2};  // far axes first, so that the nearest is drawn on top
    std::sort(order, order + 3, [&](int i, int j) { return axes[i].towardViewer < axes[j].towardViewer; });
    for (int i : order) {
        const MarkerAxis& m = axes[i];
        const ImVec2 tip(c.x + r * float(m.tip.x), c.y + r * float(m.tip.y));
        const ImVec2 tail(c.x - r * float(m.tip.x), c.y - r * float(m.tip.y));
        dl.AddLine(tail, c, (colours[i] & 0x00FFFFFF) | 0x80000000, 1.5f);
        dl.AddLine(c, tip, colours[i], std::max(2.0f, font->FontSize / 7.0f));
    }
    // Letters just beyond the tips, centred on the axis direction; a negative end's dimmer.
    for (const MarkerLabel& m : markerLabels(axes)) {
        const dvec2 unit = m.tip / glm::length(m.tip);
        const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, m.text.c_str());
        const float x = c.x + r * float(m.tip.x) + 0.6f * font->FontSize * float(unit.x);
        const float y = c.y + r * float(m.tip.y) + 0.6f * font->FontSize * float(unit.y);
        const ImU32 colour = m.positive ? colours[m.axis] : (colours[m.axis] & 0x00FFFFFF) | 0xA0000000;
        shadowedText(dl, font, font->FontSize, ImVec2(x - 0.5f * size.x, y - 0.5f * size.y), colour, m.text.c_str());
    }
    dl.PopClipRect();
}

void drawScaleBar(ImDrawList& dl, const AnnotationLayout& l, ImFont* font) {
    if (l.bar.pixels <= 0) return;
    pushClip(dl, l.scaleBar);
    if (!l.overContent(l.scaleBar)) dl.AddRectFilled(topLeft(l.scaleBar), bottomRight(l.scaleBar), Backdrop, 0.3f * font->FontSize);
    const int pad = int(std::lround(0.4f * font->FontSize));
    const int thick = std::max(2, int(font->FontSize / 5));
    // The bar centred in its box, which may be wider for the label.
    const int x0 = l.scaleBar.x + (l.scaleBar.w - l.bar.pixels) / 2, y1 = l.scaleBar.y + l.scaleBar.h - pad, y0 = y1 - thick;
    // Whole pixels, no anti-aliased edge: the bar is exactly bar.pixels long (tests measure it).
    dl.AddRectFilled(ImVec2(float(x0), float(y0)), ImVec2(float(x0 + l.bar.pixels), float(y1)), IM_COL32(255, 255, 255, 255));
    const int tick = thick + pad;
    dl.AddRectFilled(ImVec2(float(x0), float(y1 - tick)), ImVec2(float(x0 + thick), float(y1)), IM_COL32(255, 255, 255, 255));
    dl.AddRectFilled(ImVec2(float(x0 + l.bar.pixels - thick), float(y1 - tick)), ImVec2(float(x0 + l.bar.pixels), float(y1)),
                     IM_COL32(255, 255, 255, 255));
    const std::string text = scaleBarLabel(l.bar);
    const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, text.c_str());
    shadowedText(dl, font, font->FontSize, ImVec2(l.scaleBar.x + 0.5f * (l.scaleBar.w - size.x), float(y1 - tick - pad) - size.y), Text,
                 text.c_str());
    dl.PopClipRect();
}

void drawLegend(ImDrawList& dl, const AnnotationLayout& l, ImFont* font, const ViewAnnotations& a) {
    if (l.legend.empty()) return;
    pushClip(dl, l.legend);
    if (!l.overContent(l.legend)) dl.AddRectFilled(topLeft(l.legend), bottomRight(l.legend), Backdrop, 0.3f * font->FontSize);
    const float f = font->FontSize, pad = std::round(0.4f * f), line = std::round(1.2f * f);
    const std::size_t rows = std::min(a.legend.size(), l.legendLines.size());  // those the layout fitted
    for (std::size_t i = 0; i < rows; ++i) {
        const LegendEntry& e = a.legend[i];
        const float y = l.legend.y + pad + line * float(i);
        const float sx = l.legend.x + pad, sw = 3.0f * f, sy0 = y + 0.2f * f, sy1 = y + 0.9f * f;
        const std::size_t n = e.ramp.size();
        for (std::size_t k = 0; k < n; ++k) {
            const auto& c = e.ramp[k];
            dl.AddRectFilled(ImVec2(sx + sw * float(k) / float(n), sy0), ImVec2(sx + sw * float(k + 1) / float(n), sy1),
                             IM_COL32(c[0], c[1], c[2], 255));
        }
        dl.AddRect(ImVec2(sx, sy0), ImVec2(sx + sw, sy1), Faint);
        shadowedText(dl, font, f, ImVec2(sx + sw + 0.5f * f, y), Text, l.legendLines[i].c_str());
    }
    dl.PopClipRect();
}

}  // namespace

Annotator::Annotator() {
    context_ = ImGui::CreateContext(fonts_.atlas());
    ContextScope scope(context_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    if (!ImGui_ImplOpenGL3_Init("#version 450 core")) {
        ImGui::DestroyContext(context_);
        context_ = nullptr;
        throw render::ContextError("annotations: the ImGui OpenGL backend could not load OpenGL through libGL.so.1 "
                                   "(install libgl1, or pass --no-annotations)");
    }
}

Annotator::~Annotator() {
    if (!context_) return;
    {
        ContextScope scope(context_);
        ImGui_ImplOpenGL3_Shutdown();
    }
    ImGui::DestroyContext(context_);
}

void Annotator::build(ImDrawList& dl, const AnnotationLayout& l, const ViewAnnotations& a) const {
    ImFont* font = fonts_.font(l.fontPixels);
    dl.PushClipRect(topLeft(l.view), bottomRight(l.view), true);
    // Under the boxes, so that the text stays readable over a marker.
    drawLandmarkMarkers(dl, l.view, font, a.landmarks);
    drawMeasurements(dl, l.view, font, a.measurements);
    drawTiming(dl, l, font);
    drawTag(dl, l, fonts_.font(l.fontPixels * 1.5f), a.event);
    drawMarker(dl, l, font, a);
    drawScaleBar(dl, l, font);
    drawLegend(dl, l, font, a);
    dl.PopClipRect();
}

void Annotator::draw(const render::gl::Framebuffer& target, render::ViewRect rect, const ViewAnnotations& a) {
    drawInto(target.id(), {target.width(), target.height()}, rect, a);
}

void Annotator::drawInto(unsigned framebuffer, ivec2 targetSize, render::ViewRect rect, const ViewAnnotations& a) {
    ContextScope scope(context_);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(targetSize.x), float(targetSize.y));
    io.DisplayFramebufferScale = ImVec2(1, 1);
    io.DeltaTime = 1.0f / 60.0f;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    build(*ImGui::GetForegroundDrawList(), layout(targetSize, rect, a), a);
    ImGui::Render();

    // The view's compute pass wrote the colour texture as an image: the draw blends over it.
    const render::DrawTargetScope target(framebuffer);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace phasecast::annotations
