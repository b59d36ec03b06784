#include "fusion/Workspace.h"

namespace phasecast::fusion {

namespace {
struct NamedMode {
    const char* name;
    OverlayMode mode;
};
constexpr NamedMode modes[] = {{"blend", OverlayMode::Blend},   {"checkerboard", OverlayMode::Checkerboard},
                               {"fusion", OverlayMode::ColourFusion}, {"edges", OverlayMode::Edges},
                               {"swipe", OverlayMode::Swipe},   {"flicker", OverlayMode::Flicker}};

LayerSliceStyle defaultVolumeStyle(std::size_t layer) {
    LayerSliceStyle s;
    if (layer > 0) {
        s.colorMap = ColorMap::Hot;
        s.mode = OverlayMode::ColourFusion;
        s.opacity = 0.5;
    }
    return s;
}

LayerSliceStyle defaultPlaneStyle() {
    LayerSliceStyle s;
    s.opacity = 0.5;
    return s;
}
}  // namespace

const char* overlayModeName(OverlayMode mode) {
    for (const auto& m : modes)
        if (m.mode == mode) return m.name;
    return "?";
}

std::optional<OverlayMode> parseOverlayMode(const std::string& name) {
    for (const auto& m : modes)
        if (name == m.name) return m.mode;
    return std::nullopt;
}

LayerSliceStyle volumeStyle(const Workspace& w, std::size_t layer) {
    return layer < w.volumeStyles.size() ? w.volumeStyles[layer] : defaultVolumeStyle(layer);
}

LayerSliceStyle planeStyle(const Workspace& w, std::size_t layer) {
    return layer < w.planeStyles.size() ? w.planeStyles[layer] : defaultPlaneStyle();
}

LayerSliceStyle& editVolumeStyle(Workspace& w, std::size_t layer) {
    while (w.volumeStyles.size() <= layer) w.volumeStyles.push_back(defaultVolumeStyle(w.volumeStyles.size()));
    return w.volumeStyles[layer];
}

LayerSliceStyle& editPlaneStyle(Workspace& w, std::size_t layer) {
    while (w.planeStyles.size() <= layer) w.planeStyles.push_back(defaultPlaneStyle());
    return w.planeStyles[layer];
}

std::vector<ViewState> slotViews(const Workspace& w, std::size_t planeCount) {
    const std::vector<ViewSpec> defaults = defaultLayoutViews(w.layout, planeCount);
    std::vector<ViewState> views;
    for (std::size_t i = 0; i < defaults.size(); ++i) {
        if (i < w.views.size()) {
            views.push_back(w.views[i]);
        } else {
            ViewState v;
            v.spec = defaults[i];
            views.push_back(v);
        }
    }
    return views;
}

}  // namespace phasecast::fusion
