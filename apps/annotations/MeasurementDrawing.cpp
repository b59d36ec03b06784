#include "annotations/MeasurementDrawing.h"

#include <cmath>

namespace phasecast::annotations {

namespace {

constexpr ImU32 Shadow = IM_COL32(10, 10, 10, 230);
constexpr ImU32 LabelBox = IM_COL32(0, 0, 0, 170);

ImVec2 at(const Box& view, dvec2 p) { return ImVec2(float(view.x + p.x), float(view.y + p.y)); }

// The line drawn twice, dark and wide under bright and thin, so that it reads on any grey.
void line(ImDrawList& dl, ImVec2 a, ImVec2 b, ImU32 colour, float width) {
    dl.AddLine(a, b, Shadow, width + 2.0f);
    dl.AddLine(a, b, colour, width);
}

}  // namespace

ImVec2 measurementLabelCorner(const fusion::MeasurementOverlay& m, float fontPixels) {
    // Beyond the right-hand end of a distance, so that the label never covers the line it
    // measures (the line comes from the left); below and right of an angle's vertex.
    if (m.kind == fusion::MeasurementKind::Distance) {
        const dvec2 end = m.pixels[0].x >= m.pixels[1].x ? m.pixels[0] : m.pixels[1];
        return ImVec2(float(end.x) + 0.8f * fontPixels, float(end.y) - 0.55f * fontPixels);
    }
    return ImVec2(float(m.pixels[1].x) + 0.6f * fontPixels, float(m.pixels[1].y) + 0.4f * fontPixels);
}

void drawMeasurements(ImDrawList& dl, const Box& view, ImFont* font, const std::vector<fusion::MeasurementOverlay>& measurements) {
    const auto& c = MeasurementColour;
    const ImU32 colour = IM_COL32(c[0], c[1], c[2], 255);
    const float width = std::max(1.5f, font->FontSize / 9.0f), tick = 0.35f * font->FontSize;
    for (const fusion::MeasurementOverlay& m : measurements) {
        for (std::size_t i = 0; i + 1 < m.pixels.size(); ++i) line(dl, at(view, m.pixels[i]), at(view, m.pixels[i + 1]), colour, width);
        // End ticks across a distance, so that its ends read exactly where they were placed.
        if (m.kind == fusion::MeasurementKind::Distance) {
            const dvec2 d = m.pixels[1] - m.pixels[0];
            const double length = glm::length(d);
            if (length > 1e-6) {
                const dvec2 n = dvec2(-d.y, d.x) / length * double(tick);
                for (const dvec2& p : m.pixels) line(dl, at(view, p - n), at(view, p + n), colour, width);
            }
        }
        const ImVec2 corner = measurementLabelCorner(m, font->FontSize);
        const ImVec2 p(view.x + corner.x, view.y + corner.y);
        const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, m.label.c_str());
        const float pad = std::round(0.25f * font->FontSize);
        dl.AddRectFilled(ImVec2(p.x - pad, p.y - pad), ImVec2(p.x + size.x + pad, p.y + size.y + pad), LabelBox, pad);
        dl.AddText(font, font->FontSize, p, colour, m.label.c_str());
    }
}

}  // namespace phasecast::annotations
