#include "render/LayoutRenderer.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace phasecast::render {

using namespace fusion;

namespace {
constexpr FillPass::Rgba8 EmptyColour{16, 16, 20, 255};

bool viewable(const SceneFrame& frame, int planeLayer) {
    for (const PlaneAtPhase& p : frame.planes)
        if (int(p.layer) == planeLayer) return true;
    return false;
}
}  // namespace

std::vector<ViewRect> layoutViewRects(LayoutKind layout, ivec2 size) {
    std::vector<ViewRect> rects;
    for (const PixelRect& r : layoutRects(layout, size)) rects.push_back({r.origin, r.size});
    return rects;
}

PlacedView LayoutRenderer::renderView(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                      const ViewState& view, const gl::Framebuffer& target, ViewRect rect, double seconds) {
    PlacedView placed{view, rect, std::nullopt};
    if (!view.spec.isSlice()) {
        caster_.march(scene, frame, gpu, target, rect);
        return placed;
    }
    if (view.spec.kind == ViewKind::Plane && !viewable(frame, view.spec.plane)) {
        // The plane is hidden (or gone): an empty view rather than another plane's picture.
        fill_.fill({rect}, EmptyColour, target);
        return placed;
    }
    const SliceDrawing drawing = describeSlice(scene, frame, view, rect.size, seconds);
    reslice_.draw(scene, frame, gpu, drawing, target, rect);
    placed.geometry = drawing.geometry;
    return placed;
}

void LayoutRenderer::markCursor(const Scene& scene, const SceneFrame& frame, const gl::Framebuffer& target, ViewRect rect) {
    // The cursor's marker: 4 % of the reference volume's diagonal each way.
    const WorldCursor cursor = scene.workspace.cursor.value_or(centredCursor(scene));
    const auto [lo, hi] = sliceFitBounds(scene, frame);
    lines_.draw(cursorMarker(scene.camera, rect.size, cursor, 0.04 * glm::length(hi - lo)),
                std::max(0.5, std::min(rect.size.x, rect.size.y) / 512.0), target, rect);
}

std::vector<PlacedView> LayoutRenderer::render(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                               const gl::Framebuffer& target, double seconds) {
    return render(scene, frame, gpu, target, {{0, 0}, {target.width(), target.height()}}, seconds);
}

std::vector<PlacedView> LayoutRenderer::render(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                               const gl::Framebuffer& target, ViewRect area, double seconds) {
    const std::vector<ViewState> views = slotViews(scene.workspace, scene.planes.size());
    const std::vector<PixelRect> cells = layoutRects(scene.workspace.layout, area.size);
    // The gaps between the views, in passes of their own: every pixel of the area is written
    // once, and the passes need no barrier between them (they write disjoint pixels).
    std::vector<ViewRect> gaps;
    for (const PixelRect& g : uncoveredRects(cells, area.size)) gaps.push_back({g.origin + area.origin, g.size});
    fill_.fill(gaps, GapColour, target);
    std::vector<PlacedView> placed;
    for (std::size_t i = 0; i < cells.size() && i < views.size(); ++i)
        placed.push_back(renderView(scene, frame, gpu, views[i], target, {cells[i].origin + area.origin, cells[i].size}, seconds));
    // The 3D views mark the cursor only where slice views follow it; drawn after every view, so
    // that the one barrier the marker needs (it draws over the march's pixels) comes last.
    const bool followed = std::any_of(placed.begin(), placed.end(), [](const PlacedView& p) { return p.view.spec.isSlice(); });
    if (followed && scene.workspace.crosshair)
        for (const PlacedView& p : placed)
            if (!p.view.spec.isSlice()) markCursor(scene, frame, target, p.rect);
    return placed;
}

const gl::Framebuffer& LayoutRenderer::offscreen(ivec2 size) {
    if (!offscreen_ || offscreen_->width() != size.x || offscreen_->height() != size.y)
        offscreen_ = std::make_unique<gl::Framebuffer>(size.x, size.y);
    return *offscreen_;
}

RgbaImage LayoutRenderer::render(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu, ivec2 size,
                                  double seconds) {
    const gl::Framebuffer& target = offscreen(size);
    render(scene, frame, gpu, target, seconds);
    return target.read();
}

RgbaImage LayoutRenderer::renderSingle(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                       const ViewState& view, ivec2 size, double seconds) {
    const gl::Framebuffer& target = offscreen(size);
    renderView(scene, frame, gpu, view, target, {{0, 0}, size}, seconds);
    return target.read();
}

}  // namespace phasecast::render
