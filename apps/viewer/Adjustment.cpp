// Dragging the selected modality and the fan's handles in slice and plane views (Adjustment.h).
#include "viewer/Adjustment.h"

#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

#include "Options.h"
#include "fusion/PoseDrag.h"

#include <imgui.h>

#include <cmath>

namespace phasecast::app {

namespace {

constexpr double RotateRingPx = 40.0;  // the rotate handle: a ring about the cursor
constexpr double MoveHandleBelowPx = 56.0;  // the move handle: a square below the ring
constexpr double GrabPx = 7.0;              // how near a press must be to grab a handle

// The placed view under a framebuffer pixel (rows top-down), the pixel in it and its top-left
// corner (framebuffer pixels, rows top-down).
const render::PlacedView* placedViewAt(const ViewerState& s, dvec2 pixel, dvec2& local, dvec2& origin) {
    const ivec2 fb = s.framebufferSize();
    for (const render::PlacedView& v : s.views) {
        origin = dvec2(v.rect.origin.x, fb.y - (v.rect.origin.y + v.rect.size.y));
        local = pixel - origin;
        if (local.x >= 0 && local.y >= 0 && local.x < v.rect.size.x && local.y < v.rect.size.y) return &v;
    }
    return nullptr;
}

bool movable(const ViewerState& s, std::size_t m) { return m > 0 && m < modalityCount(s.scene); }

dvec3 pivotOf(const ViewerState& s) { return s.scene.workspace.cursor.value_or(fusion::centredCursor(s.scene)).world; }

Adjustment::ModalityDrag startModalityDrag(ViewerState& s, std::size_t m, const fusion::SliceGeometry& view, dvec2 press,
                                           bool rotate, bool allPhases) {
    Adjustment::ModalityDrag d;
    d.modality = m;
    d.rotate = rotate;
    d.allPhases = allPhases;
    d.press = press;
    d.view = view;
    d.pivot = pivotOf(s);
    d.before = *fieldsOf(s.scene, m).registration;
    d.phase = s.clock.phase();
    return d;
}

void applyModalityDrag(ViewerState& s, const Adjustment::ModalityDrag& d, dvec2 local) {
    const dmat4 motion = d.rotate ? fusion::dragRotation(d.view, d.pivot, d.press, local)
                                  : fusion::dragTranslation(d.view, d.press, local);
    const fusion::VolumeSequence* reference = s.scene.referenceSequence();
    *fieldsOf(s.scene, d.modality).registration = fusion::movedRegistration(
        d.before, motion, d.allPhases ? std::nullopt : std::optional<double>(d.phase),
        reference ? reference->framePhases : std::vector<double>{});
}

// Plane layer `plane` at the current frame: its texture-from-world matrix; nothing when hidden.
std::optional<dmat4> planeTextureFromWorld(const ViewerState& s, std::size_t plane) {
    for (const fusion::PlaneAtPhase& p : s.currentFrame().planes)
        if (p.layer == plane) return glm::inverse(p.worldFromTexture);
    return std::nullopt;
}

ivec2 imageSize(const fusion::PlaneLayer& p) { return {p.images->geometry.dims.x, p.images->geometry.dims.y}; }
dvec2 pixelSize(const fusion::PlaneLayer& p) { return dvec2(p.images->geometry.spacing); }

// Image pixel <-> view pixel through the plane's frame (pixel centres at integers).
dvec2 viewPixelOfImagePixel(const fusion::SliceGeometry& view, const dmat4& textureFromWorld, ivec2 size, dvec2 image) {
    const dvec3 tex((image.x + 0.5) / size.x, (image.y + 0.5) / size.y, 0.5);
    return view.pixelAt(transformPoint(glm::inverse(textureFromWorld), tex));
}
dvec2 imagePixelOfViewPixel(const fusion::SliceGeometry& view, const dmat4& textureFromWorld, ivec2 size, dvec2 local) {
    const dvec3 tex = transformPoint(textureFromWorld, view.worldAt(local));
    return {tex.x * size.x - 0.5, tex.y * size.y - 0.5};
}

bool editsFan(const ViewerState& s, const render::PlacedView& v) {
    return s.adjust.editFan && v.geometry && v.view.spec.kind == fusion::ViewKind::Plane && v.view.spec.plane >= 0 &&
           std::size_t(v.view.spec.plane) < s.scene.planes.size() &&
           s.scene.planes[std::size_t(v.view.spec.plane)].sector == fusion::SectorMode::Fan &&
           s.scene.planes[std::size_t(v.view.spec.plane)].images;
}

void applyFanDrag(ViewerState& s, const Adjustment::FanDrag& d, dvec2 local) {
    fusion::PlaneLayer& p = s.scene.planes[d.plane];
    const dvec2 image = imagePixelOfViewPixel(d.view, d.textureFromWorld, imageSize(p), local);
    p.fan = fusion::movedFanHandle(p.fan, d.handle, image, imageSize(p), pixelSize(p));
}

}  // namespace

bool beginAdjustmentDrag(ViewerState& s, dvec2 pixel, bool ctrl, bool shift) {
    dvec2 local, origin;
    const render::PlacedView* v = placedViewAt(s, pixel, local, origin);
    if (!v || !v->geometry) return false;
    if (editsFan(s, *v)) {
        const std::size_t plane = std::size_t(v->view.spec.plane);
        const fusion::PlaneLayer& p = s.scene.planes[plane];
        if (const auto textureFromWorld = planeTextureFromWorld(s, plane)) {
            const auto handles = fusion::fanHandlePixels(p.fan, imageSize(p), pixelSize(p));
            for (int h = 0; h < fusion::FanHandleCount; ++h)
                if (glm::length(viewPixelOfImagePixel(*v->geometry, *textureFromWorld, imageSize(p), handles[h]) - local) <= GrabPx) {
                    s.adjust.fanDrag = Adjustment::FanDrag{plane, fusion::FanHandle(h), origin, *v->geometry, *textureFromWorld};
                    return true;
                }
        }
    }
    if (!movable(s, s.selected)) return false;
    bool rotate = ctrl && shift, grabbed = ctrl;
    if (!grabbed && s.adjust.handles) {
        const dvec2 centre = v->geometry->pixelAt(pivotOf(s));
        const dvec2 move = centre + dvec2(0.0, MoveHandleBelowPx);
        if (std::abs(local.x - move.x) <= GrabPx && std::abs(local.y - move.y) <= GrabPx) grabbed = true;
        else if (std::abs(glm::length(local - centre) - RotateRingPx) <= GrabPx) grabbed = rotate = true;
    }
    if (!grabbed) return false;
    s.adjust.modalityDrag = startModalityDrag(s, s.selected, *v->geometry, local, rotate, s.nudgeAllPhases);
    s.adjust.dragViewOrigin = origin;
    return true;
}

bool moveAdjustmentDrag(ViewerState& s, dvec2 pixel) {
    if (s.adjust.fanDrag) {
        applyFanDrag(s, *s.adjust.fanDrag, pixel - s.adjust.fanDrag->viewOrigin);
        return true;
    }
    if (s.adjust.modalityDrag) {
        applyModalityDrag(s, *s.adjust.modalityDrag, pixel - s.adjust.dragViewOrigin);
        return true;
    }
    return false;
}

void endAdjustmentDrag(ViewerState& s) {
    if (s.adjust.modalityDrag) s.report("moved " + *fieldsOf(s.scene, s.adjust.modalityDrag->modality).name +
                                        (s.adjust.modalityDrag->allPhases ? " (all phases)" : " (this phase)"));
    s.adjust.modalityDrag.reset();
    s.adjust.fanDrag.reset();
}

void dragModality(ViewerState& s, std::size_t m, dvec2 from, dvec2 to, bool rotate, bool allPhases) {
    if (!movable(s, m)) throw UsageError("drag: pick a modality other than the reference (it does not move)");
    dvec2 local, origin;
    const render::PlacedView* v = placedViewAt(s, from, local, origin);
    if (!v || !v->geometry) throw UsageError("drag: no slice or plane view at the first pixel");
    const Adjustment::ModalityDrag d = startModalityDrag(s, m, *v->geometry, local, rotate, allPhases);
    applyModalityDrag(s, d, to - origin);
}

void moveFanHandle(ViewerState& s, std::size_t m, fusion::FanHandle handle, dvec2 to) {
    const ModalityRef ref = modalityAt(s.scene, m);
    if (!ref.plane) throw UsageError("fan: modality " + std::to_string(m) + " is not an ultrasound plane");
    fusion::PlaneLayer& p = s.scene.planes[ref.index];
    if (p.sector != fusion::SectorMode::Fan) {
        // Editing starts from the fan that covers the image.
        p.sector = fusion::SectorMode::Fan;
        p.fan = fusion::Sector{};
    }
    for (const render::PlacedView& v : s.views) {
        if (!v.geometry || v.view.spec.kind != fusion::ViewKind::Plane || std::size_t(v.view.spec.plane) != ref.index) continue;
        const auto textureFromWorld = planeTextureFromWorld(s, ref.index);
        if (!textureFromWorld) break;
        const ivec2 fb = s.framebufferSize();
        const dvec2 origin(v.rect.origin.x, fb.y - (v.rect.origin.y + v.rect.size.y));
        applyFanDrag(s, Adjustment::FanDrag{ref.index, handle, origin, *v.geometry, *textureFromWorld}, to - origin);
        return;
    }
    throw UsageError("fan: no plane view of " + p.name + " (views plane:" + std::to_string(ref.index) + ")");
}

void drawAdjustmentHandles(ViewerState& s) {
    if (!s.sceneReady || !ImGui::GetCurrentContext()) return;
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const ivec2 fb = s.framebufferSize();
    const float scale = 1.0f / std::max(ImGui::GetIO().DisplayFramebufferScale.x, 1.0f);  // framebuffer -> UI points
    const auto ui = [&](dvec2 origin, dvec2 local) { return ImVec2(float(origin.x + local.x) * scale, float(origin.y + local.y) * scale); };
    for (const render::PlacedView& v : s.views) {
        if (!v.geometry) continue;
        const dvec2 origin(v.rect.origin.x, fb.y - (v.rect.origin.y + v.rect.size.y));
        dl->PushClipRect(ui(origin, {0, 0}), ui(origin, dvec2(v.rect.size)), true);
        if (editsFan(s, v)) {
            const std::size_t plane = std::size_t(v.view.spec.plane);
            const fusion::PlaneLayer& p = s.scene.planes[plane];
            if (const auto textureFromWorld = planeTextureFromWorld(s, plane)) {
                const auto handles = fusion::fanHandlePixels(p.fan, imageSize(p), pixelSize(p));
                const ImVec2 apex = ui(origin, viewPixelOfImagePixel(*v.geometry, *textureFromWorld, imageSize(p), handles[0]));
                for (int h = 0; h < fusion::FanHandleCount; ++h) {
                    const ImVec2 at = ui(origin, viewPixelOfImagePixel(*v.geometry, *textureFromWorld, imageSize(p), handles[h]));
                    if (h == 1 || h == 2) dl->AddLine(apex, at, IM_COL32(80, 220, 255, 160), 1.0f);
                    dl->AddCircleFilled(at, 5.0f * scale + 1.0f, IM_COL32(80, 220, 255, 230));
                }
            }
        } else if (s.adjust.handles && movable(s, s.selected)) {
            const dvec2 centre = v.geometry->pixelAt(pivotOf(s));
            dl->AddCircle(ui(origin, centre), float(RotateRingPx) * scale, IM_COL32(255, 170, 60, 200), 48, 2.0f);
            const ImVec2 a = ui(origin, centre + dvec2(-5.0, MoveHandleBelowPx - 5.0));
            const ImVec2 b = ui(origin, centre + dvec2(5.0, MoveHandleBelowPx + 5.0));
            dl->AddRectFilled(a, b, IM_COL32(255, 170, 60, 220));
        }
        dl->PopClipRect();
    }
}

}  // namespace phasecast::app
