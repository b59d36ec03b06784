#include "fusion/Layout.h"

#include <algorithm>

namespace phasecast::fusion {

namespace {
struct NamedLayout {
    const char* name;
    LayoutKind layout;
};
constexpr NamedLayout layouts[] = {{"1", LayoutKind::Single},
                                   {"1x2", LayoutKind::OneByTwo},
                                   {"2x2", LayoutKind::TwoByTwo},
                                   {"1+3", LayoutKind::OnePlusThree},
                                   {"plane", LayoutKind::PlaneCheck},
                                   {"cardiac", LayoutKind::Cardiac}};

// A cell of a grid over [x0, x1) x [y0, y1) in picture rows (top-down) turned into a GL rect.
PixelRect cell(ivec2 target, int x0, int x1, int top, int bottom) {
    const int g = LayoutGap / 2;
    const int left = x0 == 0 ? 0 : x0 + g, right = x1 == target.x ? x1 : x1 - (LayoutGap - g);
    const int t = top == 0 ? 0 : top + g, b = bottom == target.y ? bottom : bottom - (LayoutGap - g);
    PixelRect r;
    r.size = glm::max(ivec2(right - left, b - t), ivec2(1));
    r.origin = ivec2(left, target.y - t - r.size.y);
    r.origin = glm::max(r.origin, ivec2(0));
    return r;
}
}  // namespace

const char* layoutName(LayoutKind layout) {
    for (const auto& l : layouts)
        if (l.layout == layout) return l.name;
    return "?";
}

std::optional<LayoutKind> parseLayout(const std::string& name) {
    for (const auto& l : layouts)
        if (name == l.name) return l.layout;
    return std::nullopt;
}

std::size_t layoutSlots(LayoutKind layout) {
    switch (layout) {
    case LayoutKind::Single: return 1;
    case LayoutKind::OneByTwo:
    case LayoutKind::PlaneCheck:
    case LayoutKind::Cardiac: return 2;
    case LayoutKind::TwoByTwo:
    case LayoutKind::OnePlusThree: return 4;
    }
    return 1;
}

std::vector<ViewSpec> defaultLayoutViews(LayoutKind layout, std::size_t planeCount) {
    const ViewSpec threeD{ViewKind::ThreeD, 0};
    switch (layout) {
    case LayoutKind::Single: return {threeD};
    case LayoutKind::OneByTwo:
    case LayoutKind::Cardiac: return {threeD, {ViewKind::Acquired, 0}};
    case LayoutKind::PlaneCheck: return {threeD, planeCount > 0 ? ViewSpec{ViewKind::Plane, 0} : ViewSpec{ViewKind::Acquired, 0}};
    case LayoutKind::TwoByTwo:
    case LayoutKind::OnePlusThree:
        return {threeD, {ViewKind::Axial, 0}, {ViewKind::Coronal, 0}, {ViewKind::Sagittal, 0}};
    }
    return {threeD};
}

std::vector<PixelRect> layoutRects(LayoutKind layout, ivec2 target) {
    const int w = target.x, h = target.y, hw = w / 2, hh = h / 2;
    switch (layout) {
    case LayoutKind::Single: return {{{0, 0}, target}};
    case LayoutKind::OneByTwo:
    case LayoutKind::PlaneCheck:
    case LayoutKind::Cardiac: return {cell(target, 0, hw, 0, h), cell(target, hw, w, 0, h)};
    case LayoutKind::TwoByTwo:
        return {cell(target, 0, hw, 0, hh), cell(target, hw, w, 0, hh), cell(target, 0, hw, hh, h),
                cell(target, hw, w, hh, h)};
    case LayoutKind::OnePlusThree: {
        const int split = (2 * w) / 3, third = h / 3;
        return {cell(target, 0, split, 0, h), cell(target, split, w, 0, third), cell(target, split, w, third, 2 * third),
                cell(target, split, w, 2 * third, h)};
    }
    }
    return {{{0, 0}, target}};
}

std::vector<PixelRect> uncoveredRects(const std::vector<PixelRect>& rects, ivec2 target) {
    // Bands between consecutive horizontal edges: within one, every rectangle either covers
    // the whole band's height or none of it, so the uncovered pixels are runs along x.
    std::vector<int> edges{0, target.y};
    for (const PixelRect& r : rects) {
        edges.push_back(std::clamp(r.origin.y, 0, target.y));
        edges.push_back(std::clamp(r.origin.y + r.size.y, 0, target.y));
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<PixelRect> gaps;
    for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
        const int y0 = edges[b], y1 = edges[b + 1];
        std::vector<std::pair<int, int>> covered;  // [x0, x1) of the rectangles spanning the band
        for (const PixelRect& r : rects)
            if (r.origin.y <= y0 && r.origin.y + r.size.y >= y1)
                covered.emplace_back(std::clamp(r.origin.x, 0, target.x), std::clamp(r.origin.x + r.size.x, 0, target.x));
        std::sort(covered.begin(), covered.end());
        int x = 0;
        for (const auto& [c0, c1] : covered) {
            if (c0 > x) gaps.push_back({{x, y0}, {c0 - x, y1 - y0}});
            x = std::max(x, c1);
        }
        if (x < target.x) gaps.push_back({{x, y0}, {target.x - x, y1 - y0}});
    }
    return gaps;
}

std::optional<SlotHit> slotAt(const std::vector<PixelRect>& rects, ivec2 target, dvec2 topDown) {
    for (std::size_t i = 0; i < rects.size(); ++i) {
        const PixelRect& r = rects[i];
        const double top = target.y - (r.origin.y + r.size.y);
        const dvec2 local(topDown.x - r.origin.x, topDown.y - top);
        if (local.x >= 0 && local.y >= 0 && local.x < r.size.x && local.y < r.size.y) return SlotHit{i, local};
    }
    return std::nullopt;
}

}  // namespace phasecast::fusion
