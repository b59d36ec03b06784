// Where each annotation goes in a view: boxes in picture pixels (rows top-down, the whole
// target's coordinates), in the corners where the heart is not: timing top-left, ED/ES tag
// top-right, legend bottom-left, orientation marker bottom-right, scale bar left of the
// marker. Nothing is drawn outside these boxes; tests compare pictures inside and outside.
#pragma once

#include "annotations/AnnotationFont.h"
#include "annotations/Annotations.h"
#include "render/ViewRect.h"

#include <string>
#include <vector>

namespace phasecast::annotations {

struct Box {
    int x = 0, y = 0, w = 0, h = 0;  // top-left pixel, rows top-down
    bool empty() const { return w <= 0 || h <= 0; }
    bool contains(int px, int py) const { return px >= x && px < x + w && py >= y && py < y + h; }
};

struct AnnotationLayout {
    float fontPixels = 12;
    bool compact = false;   // small views (under 240 x 150): no legend, no per-modality frames
    Box view;               // the view rectangle itself
    Box timing, tag, marker, scaleBar, legend;
    std::vector<std::string> timingLines;
    std::vector<std::string> legendLines;  // each legend row's text, cut to fit the box
    ScaleBar bar;           // pixels == 0: no scale bar
    std::vector<Box> all() const { return {timing, tag, marker, scaleBar, legend}; }
    // A slice or plane view's data (ViewAnnotations::content) in the target's pixels; empty for a
    // 3D view. A box that overlaps it is drawn translucent: its text and strokes with their
    // shadow, but no backdrop, no disc, a see-through tag, so that the anatomy stays visible.
    Box content;
    bool overContent(const Box& b) const {
        return !content.empty() && !b.empty() && b.x < content.x + content.w && content.x < b.x + b.w &&
               b.y < content.y + content.h && content.y < b.y + b.h;
    }
};

// The scale bar's label: "20 mm", "0.5 mm".
std::string scaleBarLabel(const ScaleBar& bar);

// The text size for a view of this height: about a 36th of it, 12 to 32 pixels.
float annotationFontPixels(int viewHeight);
AnnotationLayout layoutAnnotations(const AnnotationFonts& fonts, ivec2 targetSize, render::ViewRect rect,
                                   const ViewAnnotations& a);

}  // namespace phasecast::annotations
