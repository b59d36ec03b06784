// Layouts of the review workspace: which views a layout holds by default and where each view's
// rectangle lies in one render target (GL convention: lower-left origin, y up, as
// render::ViewRect), with a gap of `Gap` pixels between views.
//   1     one view (3d)
//   1x2   two side by side (3d | acquired)
//   2x2   3d | axial over coronal | sagittal
//   1+3   a large 3d on the left, axial, coronal and sagittal stacked on the right
//   plane 3d | plane:0 (the registration check beside the volume)
//   cardiac  3d | acquired: the workspace of a thick-slice stack (a cine short-axis stack), whose
//            coronal and sagittal reformats are smears of a few slices; its 3D view looks
//            along the slice axis as the acquired view shows it (fusion/DefaultScene.h)
#pragma once

#include "fusion/ViewSpec.h"

#include <optional>
#include <string>
#include <vector>

namespace phasecast::fusion {

enum class LayoutKind { Single, OneByTwo, TwoByTwo, OnePlusThree, PlaneCheck, Cardiac };
inline constexpr int LayoutCount = 6;  // the viewer's V key cycles through them in this order

const char* layoutName(LayoutKind layout);
std::optional<LayoutKind> parseLayout(const std::string& name);
std::size_t layoutSlots(LayoutKind layout);
// The views a layout shows when the scene names none; `plane` falls back to `acquired` when the
// scene has no ultrasound plane.
std::vector<ViewSpec> defaultLayoutViews(LayoutKind layout, std::size_t planeCount);

struct PixelRect {
    ivec2 origin{0, 0};  // lower-left pixel, y up
    ivec2 size{0, 0};
};

inline constexpr int LayoutGap = 2;
// One rectangle per slot, in slot order, tiling `target` with gaps; every rectangle at least
// one pixel.
std::vector<PixelRect> layoutRects(LayoutKind layout, ivec2 target);
// The pixels of `target` that none of `rects` covers (a layout's gaps), as disjoint rectangles:
// one per horizontal band between the rectangles' edges and uncovered run within it. The
// layout renderer fills them in small passes of their own instead of clearing the whole target
// first (a full-target clear goes through the graphics pipeline, which datacenter GPUs run on
// a few units: docs/PERFORMANCE.md).
std::vector<PixelRect> uncoveredRects(const std::vector<PixelRect>& rects, ivec2 target);

// The slot under a point of the target in picture coordinates (top-down, as mouse positions)
// and that point in the slot's own picture coordinates; nothing in a gap or outside.
struct SlotHit {
    std::size_t slot = 0;
    dvec2 pixel{0.0};
};
std::optional<SlotHit> slotAt(const std::vector<PixelRect>& rects, ivec2 target, dvec2 topDown);

}  // namespace phasecast::fusion
