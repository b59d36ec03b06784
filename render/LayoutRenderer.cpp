#include "render/LayoutRenderer.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace phasecast::render {

using namespace fusion;

namespace {
// The colour of the gaps between views: dark gray, so that black backgrounds stay apart.
constexpr std::uint8_t GapColour[4] = {48, 48, 52, 255};
constexpr std::uint8_t EmptyColour[4] = {16, 16, 20, 255};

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
        if (markCursor_ && scene.workspace.crosshair) {
            // The cursor's marker: 4 % of the reference volume's diagonal each way.
            const WorldCursor cursor = scene.workspace.cursor.value_or(centredCursor(scene));
            const auto [lo, hi] = sliceFitBounds(scene, frame);
            lines_.draw(cursorMarker(scene.camera, rect.size, cursor, 0.04 * glm::length(hi - lo)),
                        std::max(0.5, std::min(rect.size.x, rect.size.y) / 512.0), target, rect);
        }
        return placed;
    }
    if (view.spec.kind == ViewKind::Plane && !viewable(frame, view.spec.plane)) {
        // The plane is hidden (or gone): an empty view rather than another plane's picture.
        glClearTexSubImage(target.colour().id(), 0, rect.origin.x, rect.origin.y, 0, rect.size.x, rect.size.y, 1, GL_RGBA,
                           GL_UNSIGNED_BYTE, EmptyColour);
        return placed;
    }
    const SliceDrawing drawing = describeSlice(scene, frame, view, rect.size, seconds);
    reslice_.draw(scene, frame, gpu, drawing, target, rect);
    placed.geometry = drawing.geometry;
    return placed;
}

std::vector<PlacedView> LayoutRenderer::render(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                               const gl::Framebuffer& target, double seconds) {
    return render(scene, frame, gpu, target, {{0, 0}, {target.width(), target.height()}}, seconds);
}

std::vector<PlacedView> LayoutRenderer::render(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                               const gl::Framebuffer& target, ViewRect area, double seconds) {
    const std::vector<ViewState> views = slotViews(scene.workspace, scene.planes.size());
    std::vector<ViewRect> rects = layoutViewRects(scene.workspace.layout, area.size);
    for (ViewRect& r : rects) r.origin += area.origin;
    if (rects.size() > 1)
        glClearTexSubImage(target.colour().id(), 0, area.origin.x, area.origin.y, 0, area.size.x, area.size.y, 1, GL_RGBA,
                           GL_UNSIGNED_BYTE, GapColour);
    // The 3D views mark the cursor only where slice views follow it.
    markCursor_ = std::any_of(views.begin(), views.begin() + std::ptrdiff_t(std::min(views.size(), rects.size())),
                              [](const ViewState& v) { return v.spec.isSlice(); });
    std::vector<PlacedView> placed;
    for (std::size_t i = 0; i < rects.size() && i < views.size(); ++i)
        placed.push_back(renderView(scene, frame, gpu, views[i], target, rects[i], seconds));
    markCursor_ = false;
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

std::vector<PlacedView> LayoutRenderer::draw(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                             ivec2 viewport, double seconds) {
    GLint window = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &window);
    const gl::Framebuffer& target = offscreen(viewport);
    std::vector<PlacedView> placed = render(scene, frame, gpu, target, seconds);
    target.blitTo(GLuint(window));
    return placed;
}

}  // namespace phasecast::render
