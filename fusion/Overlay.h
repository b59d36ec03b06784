// How the layers of a slice or plane view are shown, one style per layer: window/level and a
// colour map (volumes; planes keep their own window, level and colour map), an opacity, and how
// the layer goes over the layers below it (the reference MR first):
// - Blend: alpha blend with the style's opacity;
// - Checkerboard: squares of `checkerMm` on the view, alternately this layer and what is below;
// - ColourFusion: what is below in gray, this layer in a colour map (hot when its map is gray),
//   its opacity weighted by its own gray (dark ultrasound, i.e. blood, lets the MR through);
// - Edges: the edges of this layer (its gradient on the view) drawn over what is below;
// - Swipe: this layer left of `swipe` (a fraction of the view's width), what is below right of it;
// - Flicker: this layer and what is below in turn, `flickerHz` times a second of wall time.
// The CPU reference (render/reference/CpuReslice) implements these with the functions below;
// shaders/reslice.comp mirrors them.
#pragma once

#include "fusion/ColourMap.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace phasecast::fusion {

enum class OverlayMode { Blend, Checkerboard, ColourFusion, Edges, Swipe, Flicker };

const char* overlayModeName(OverlayMode mode);
std::optional<OverlayMode> parseOverlayMode(const std::string& name);

struct LayerSliceStyle {
    // Volumes: the displayed value range is level +- window / 2 (physical units); window 0
    // means automatic (the 1st to 99th percentile of the layer's first frame).
    double window = 0.0, level = 0.0;
    ColorMap colorMap = ColorMap::Gray;
    double opacity = 1.0;
    OverlayMode mode = OverlayMode::Blend;
    double checkerMm = 10.0;
    double swipe = 0.5;
    double flickerHz = 1.0;
    bool operator==(const LayerSliceStyle&) const = default;
};

// Gray value g in [0,1] on the display for a physical value under (window, level), in double
// precision; the pass quantizes to 8 bits only at the end.
inline double windowed(double value, double window, double level) {
    return std::clamp((value - (level - 0.5 * window)) / window, 0.0, 1.0);
}

// The edge strength in [0,1] from the windowed gray differences to the right and down
// neighbours (one pixel apart): a gradient of 1/4 of the display range per pixel is a full edge.
inline double edgeStrength(double dRight, double dDown) {
    return std::clamp(4.0 * std::sqrt(dRight * dRight + dDown * dDown), 0.0, 1.0);
}

// Is a view pixel in a "this layer" square of the checkerboard: inPlaneMm is the pixel centre's
// position on the view in mm from its top-left corner.
inline bool checkerShowsLayer(dvec2 inPlaneMm, double squareMm) {
    const long i = long(std::floor(inPlaneMm.x / squareMm)) + long(std::floor(inPlaneMm.y / squareMm));
    return (i & 1) == 0;
}

}  // namespace phasecast::fusion

namespace phasecast::fusion {

// Flicker: the layer is shown in the first half of each period of 1/flickerHz seconds.
inline bool flickerShowsLayer(double seconds, double flickerHz) {
    return std::fmod(std::max(seconds, 0.0) * std::max(flickerHz, 1e-3), 1.0) < 0.5;
}

}  // namespace phasecast::fusion
