// Placing landmarks by clicking, in whichever view is under the mouse: in a 3D view the first
// opaque hit of the volume along the ray (or where it meets a plane), in a slice or plane view
// the exact world point under the mouse on that view's plane (SliceGeometry::worldAt, the
// inverse of the pixelAt that draws the markers: no snapping to voxel centres). Undo and redo
// of landmark edits; what the markers show.
#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

#include "fusion/PhaseMapping.h"
#include "fusion/RayPick.h"

#include <cmath>
#include <optional>

namespace phasecast::app {

namespace {

// The placed view under a framebuffer pixel (rows top-down) and the pixel in it.
const render::PlacedView* viewUnder(const ViewerState& s, dvec2 pixel, ivec2 pictureSize, dvec2& local) {
    for (const render::PlacedView& v : s.views) {
        const double top = pictureSize.y - (v.rect.origin.y + v.rect.size.y);
        local = dvec2(pixel.x - v.rect.origin.x, pixel.y - top);
        if (local.x >= 0 && local.y >= 0 && local.x < v.rect.size.x && local.y < v.rect.size.y) return &v;
    }
    return nullptr;
}

bool insideUnitBox(const dvec3& t, bool planar) {
    const double eps = 1e-9;
    return t.x >= -eps && t.x <= 1 + eps && t.y >= -eps && t.y <= 1 + eps && (planar || (t.z >= -eps && t.z <= 1 + eps));
}

// Whether a world point lies in volume layer `layer` (its box at this frame) or on plane layer
// `layer` (its frame rectangle, within 1e-6 mm of its plane).
bool insideModality(const fusion::SceneFrame& frame, const ModalityRef& m, const dvec3& world) {
    if (m.plane) {
        for (const fusion::PlaneAtPhase& p : frame.planes)
            if (p.layer == m.index) {
                const dvec3 t = transformPoint(glm::inverse(p.worldFromTexture), world);
                const dvec3 normal = glm::normalize(glm::cross(dvec3(p.worldFromTexture[0]), dvec3(p.worldFromTexture[1])));
                const double off = glm::dot(world - transformPoint(p.worldFromTexture, {t.x, t.y, 0.5}), normal);
                return insideUnitBox(t, true) && std::abs(off) < 1e-6;
            }
        return false;
    }
    for (const fusion::VolumeAtPhase& v : frame.volumes)
        if (v.layer == m.index) return insideUnitBox(transformPoint(v.textureFromWorld, world), false);
    return false;
}

// The point the click places, in the reference world, or nothing (with the reason reported).
std::optional<dvec3> placedPoint(ViewerState& s, bool reference, dvec2 pixel, ivec2 pictureSize) {
    const fusion::SceneFrame frame = s.currentFrame();
    const ModalityRef m = reference ? ModalityRef{false, 0} : modalityAt(s.scene, s.landmarks.modality);
    const std::string& name = *fieldsOf(s.scene, reference ? 0 : s.landmarks.modality).name;
    ivec2 viewSize = pictureSize;
    dvec2 local = pixel;
    const render::PlacedView* v = s.views.empty() ? nullptr : viewUnder(s, pixel, pictureSize, local);
    if (!s.views.empty() && !v) {
        s.report("landmarks: click in a view", true);
        return std::nullopt;
    }
    if (v && v->view.spec.isSlice()) {
        if (!v->geometry) {
            s.report("landmarks: view " + v->view.spec.name() + " shows nothing", true);
            return std::nullopt;
        }
        // A plane's point lies on its plane: only its own plane view (or a 3D view) places it.
        if (m.plane && !(v->view.spec.kind == fusion::ViewKind::Plane && std::size_t(v->view.spec.plane) == m.index)) {
            s.report("landmarks: place the point of " + name + " in its plane view (plane:" + std::to_string(m.index) +
                         ") or a 3D view", true);
            return std::nullopt;
        }
        const dvec3 world = v->geometry->worldAt(local);
        if (!insideModality(frame, m, world)) {
            s.report("landmarks: that point of " + v->view.spec.name() + " is outside " + name, true);
            return std::nullopt;
        }
        return world;
    }
    if (v) viewSize = v->rect.size;
    const fusion::PickRay ray = fusion::rayThroughPixel(s.scene.camera, viewSize, local);
    const auto hit = m.plane ? fusion::pickPlane(s.scene, frame, m.index, ray) : fusion::pickVolume(s.scene, frame, m.index, ray);
    if (!hit) {
        s.report(m.plane ? "landmarks: the ray misses " + name : "landmarks: nothing opaque of " + name + " under the cursor", true);
        return std::nullopt;
    }
    return hit->world;
}

}  // namespace

bool pickLandmark(ViewerState& s, bool reference, dvec2 pixel, ivec2 pictureSize) {
    Landmarking& l = s.landmarks;
    if (s.scene.volumes.empty()) {
        s.report("landmarks: the scene has no reference volume", true);
        return false;
    }
    if (l.modality == 0 || l.modality >= modalityCount(s.scene)) {
        if (modalityCount(s.scene) < 2) {
            s.report("landmarks: add a modality to register first", true);
            return false;
        }
        selectLandmarkModality(l, s.scene, 1);
    }
    if (!reference && !l.pendingReference) {
        s.report("landmarks: place the reference point first", true);
        return false;
    }
    const std::optional<dvec3> world = placedPoint(s, reference, pixel, pictureSize);
    if (!world) return false;
    if (reference) {
        l.pendingReference = *world;
        l.mode = Landmarking::Mode::Modality;
        s.report("landmark on " + s.scene.volumes[0].name + "; now click the same point on " + *fieldsOf(s.scene, l.modality).name);
        return true;
    }
    const auto& phases = s.scene.referenceSequence()->framePhases;
    const double phase = phases[fusion::nearestFrame(phases, s.clock.phase())];
    // Kept in the modality's own world (the fit then gives referenceFromModality directly).
    const dmat4 modalityFromReference = glm::inverse(fieldsOf(s.scene, l.modality).registration->at(s.clock.phase()));
    l.addPair({phase, *l.pendingReference, transformPoint(modalityFromReference, *world), false});
    l.pendingReference.reset();
    l.mode = Landmarking::Mode::Reference;
    s.report("landmark pair " + std::to_string(l.pairs.size()) + " placed");
    return true;
}

void showLandmarks(ViewerState& s) {
    storeLandmarks(s.landmarks, s.scene);
    std::optional<fusion::LandmarkMarker> pending;
    if (s.landmarks.pendingReference) {
        pending.emplace();
        pending->number = int(s.landmarks.pairs.size()) + 1;
        pending->world = *s.landmarks.pendingReference;
    }
    if (s.view) s.view->setExtraLandmark(pending);
}

void undoLandmarkEdit(ViewerState& s, bool redo) {
    Landmarking& l = s.landmarks;
    const std::string what = redo ? l.history.redoName() : l.history.undoName();
    if (redo ? l.redo() : l.undo()) s.report(std::string(redo ? "redo: " : "undo: ") + what);
    else s.report(redo ? "nothing to redo" : "nothing to undo");
}

}  // namespace phasecast::app
