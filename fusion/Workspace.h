// The review workspace of a scene: the layout, the view in each slot, the world cursor, what
// slice views draw over the picture (crosshair, plane intersection lines) and one slice style
// per layer. Plain data, saved in the scene file.
#pragma once

#include "fusion/Layout.h"
#include "fusion/Overlay.h"
#include "fusion/ViewSpec.h"

#include <optional>
#include <vector>

namespace phasecast::fusion {

struct Workspace {
    LayoutKind layout = LayoutKind::Single;
    std::vector<ViewState> views;        // per slot; slots beyond take the layout's defaults
    std::optional<WorldCursor> cursor;   // unset: the centre of the scene
    bool crosshair = true;
    bool intersectionLines = true;
    std::vector<LayerSliceStyle> volumeStyles;  // by volume layer; missing ones take defaults
    std::vector<LayerSliceStyle> planeStyles;   // by plane layer
    bool operator==(const Workspace&) const = default;
};

// The style of a layer: the one set, else the default (the reference volume gray and opaque;
// other volumes hot in colour fusion at 0.5; planes alpha-blended at 0.5).
LayerSliceStyle volumeStyle(const Workspace& workspace, std::size_t layer);
LayerSliceStyle planeStyle(const Workspace& workspace, std::size_t layer);
LayerSliceStyle& editVolumeStyle(Workspace& workspace, std::size_t layer);
LayerSliceStyle& editPlaneStyle(Workspace& workspace, std::size_t layer);

// The view of every slot of the layout: those set, then the layout's defaults.
std::vector<ViewState> slotViews(const Workspace& workspace, std::size_t planeCount);

}  // namespace phasecast::fusion
