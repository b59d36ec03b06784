// The review workspace in the viewer: clicks and scrolling in slice views move the one world
// cursor that every slice view follows; the layout switch.
#include "viewer/ViewerState.h"

#include "fusion/DefaultScene.h"
#include "fusion/RayPick.h"
#include "fusion/Views.h"

#include <algorithm>

namespace phasecast::app {

namespace {
// The slice view under a framebuffer pixel (rows top-down) and the pixel in that view.
const render::PlacedView* sliceViewAt(const ViewerState& s, dvec2 pixel, dvec2& local) {
    const ivec2 fb = s.framebufferSize();
    for (const render::PlacedView& v : s.views) {
        const double top = fb.y - (v.rect.origin.y + v.rect.size.y);
        local = dvec2(pixel.x - v.rect.origin.x, pixel.y - top);
        if (local.x >= 0 && local.y >= 0 && local.x < v.rect.size.x && local.y < v.rect.size.y)
            return v.geometry ? &v : nullptr;
    }
    return nullptr;
}
}  // namespace

bool clickSliceView(ViewerState& s, dvec2 pixel) {
    dvec2 local;
    const render::PlacedView* v = sliceViewAt(s, pixel, local);
    if (!v) return false;
    s.scene.workspace.cursor = fusion::clickCursor(*v->geometry, local);
    return true;
}

bool scrollSliceView(ViewerState& s, dvec2 pixel, int steps) {
    dvec2 local;
    const render::PlacedView* v = sliceViewAt(s, pixel, local);
    if (!v) return false;
    const fusion::SceneFrame frame = s.currentFrame();
    const fusion::WorldCursor cursor = s.scene.workspace.cursor.value_or(fusion::centredCursor(s.scene));
    s.scene.workspace.cursor = fusion::scrollCursor(s.scene, frame, v->view, *v->geometry, cursor, steps);
    return true;
}

bool threeDViewAt(const ViewerState& s, dvec2 pixel, ivec2& size, dvec2& local) {
    if (s.views.empty()) {
        size = s.framebufferSize();
        local = pixel;
        return true;
    }
    const ivec2 fb = s.framebufferSize();
    for (const render::PlacedView& v : s.views) {
        const double top = fb.y - (v.rect.origin.y + v.rect.size.y);
        const dvec2 p(pixel.x - v.rect.origin.x, pixel.y - top);
        if (p.x >= 0 && p.y >= 0 && p.x < v.rect.size.x && p.y < v.rect.size.y &&
            v.view.spec.kind == fusion::ViewKind::ThreeD) {
            size = v.rect.size;
            local = p;
            return true;
        }
    }
    return false;
}

bool clickThreeDView(ViewerState& s, dvec2 pixel) {
    const bool linked = std::any_of(s.views.begin(), s.views.end(), [](const render::PlacedView& v) { return bool(v.geometry); });
    ivec2 size;
    dvec2 local;
    if (!linked || s.scene.volumes.empty() || !threeDViewAt(s, pixel, size, local)) return false;
    const fusion::SceneFrame frame = s.currentFrame();
    const auto hit = fusion::pickVolume(s.scene, frame, 0, fusion::rayThroughPixel(s.scene.camera, size, local));
    if (!hit) {
        s.report("cursor: nothing opaque of " + s.scene.volumes[0].name + " under the mouse");
        return false;
    }
    s.scene.workspace.cursor = fusion::WorldCursor{hit->world};
    return true;
}

void placeViewsAsCaptured(ViewerState& s) {
    const ivec2 fb = s.framebufferSize();
    if (!s.captureTarget || s.captureTarget->width() != fb.x || s.captureTarget->height() != fb.y)
        s.captureTarget = std::make_unique<render::gl::Framebuffer>(fb.x, fb.y);
    s.views = s.caster->render(s.scene, s.currentFrame(), *s.gpu, *s.captureTarget);
}

void setLayout(ViewerState& s, fusion::LayoutKind layout) {
    // A new layout shows its own views and a default camera the layout's (as `render --layout`).
    fusion::applyLayout(s.scene, layout);
    s.views.clear();  // placed again by the next frame
}

}  // namespace phasecast::app
