#include "annotations/LandmarkDrawing.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace phasecast::annotations {

float landmarkMarkerRadius(float fontPixels) { return std::max(4.0f, std::round(0.4f * fontPixels)); }

namespace {

constexpr ImU32 Rim = IM_COL32(10, 10, 10, 230);

ImU32 colourOf(const fusion::LandmarkMarker& m, int alpha) {
    const auto& c = m.reference ? ReferenceLandmarkColour : MovingLandmarkColour;
    return IM_COL32(c[0], c[1], c[2], alpha);
}

}  // namespace

void drawLandmarkMarkers(ImDrawList& dl, const Box& view, ImFont* font, const std::vector<fusion::LandmarkMarker>& markers) {
    const float r = landmarkMarkerRadius(font->FontSize);
    // Pairs of other phases first, so that the ones placed at the frame shown stay on top.
    std::vector<const fusion::LandmarkMarker*> order;
    for (const auto& m : markers) order.push_back(&m);
    std::stable_sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->otherPhase > b->otherPhase; });
    for (const fusion::LandmarkMarker* m : order) {
        const ImVec2 c(float(view.x + m->pixel.x), float(view.y + m->pixel.y));
        const ImU32 colour = colourOf(*m, m->otherPhase ? 170 : 255);
        if (m->otherPhase) {
            // Placed at another frame: the anatomy has moved since, so a ring, not a fill.
            dl.AddCircle(c, r + 0.5f, Rim, 24, 3.0f);
            dl.AddCircle(c, r + 0.5f, colour, 24, 1.5f);
        } else if (m->target) {
            const float d = r + 1.5f;
            const ImVec2 p[4] = {{c.x, c.y - d}, {c.x + d, c.y}, {c.x, c.y + d}, {c.x - d, c.y}};
            dl.AddQuadFilled(p[0], p[1], p[2], p[3], colour);
            dl.AddQuad(p[0], p[1], p[2], p[3], Rim, 1.0f);
        } else {
            dl.AddCircleFilled(c, r, colour, 24);
            dl.AddCircle(c, r + 0.5f, Rim, 24, 1.0f);
        }
        // The pair number up and to the right, with a dark shadow for contrast on bright anatomy.
        const std::string label = std::to_string(m->number);
        const ImVec2 at(c.x + r + 1.0f, c.y - r - 0.8f * font->FontSize);
        dl.AddText(font, font->FontSize, ImVec2(at.x + 1, at.y + 1), Rim, label.c_str());
        dl.AddText(font, font->FontSize, at, colour, label.c_str());
    }
}

}  // namespace phasecast::annotations
