#include "fusion/PlanePlacement.h"

#include "fusion/DefaultScene.h"
#include "fusion/FanHandles.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

namespace {

// LPS: +x the patient's left, +y posterior, +z superior.
const dvec3 kLeft(1.0, 0.0, 0.0), kPosterior(0.0, 1.0, 0.0);
// From the apex towards the base: the apex points left, anterior and inferior.
const dvec3 kBaseward = glm::normalize(dvec3(-1.0, 1.0, 1.0));
// From the right ventricle to the left one, in the short-axis plane: the right ventricle lies
// right and anterior of the left one.
const dvec3 kRightToLeftVentricle = glm::normalize(dvec3(1.0, 1.0, 0.0));

// `d` projected onto the plane square to `n`, unit; `fallback` (already square to n) when `d`
// lies along n.
dvec3 inPlane(const dvec3& d, const dvec3& n, const dvec3& fallback) {
    const dvec3 p = d - glm::dot(d, n) * n;
    return glm::length(p) > 1e-6 ? glm::normalize(p) : fallback;
}

// Columns u, rows v, normal u x v.
dmat3 frame(const dvec3& u, const dvec3& v) { return dmat3(u, v, glm::cross(u, v)); }

}  // namespace

const char* echoViewName(EchoView view) {
    switch (view) {
    case EchoView::Acquired: return "acquired";
    case EchoView::ParasternalShort: return "psax";
    case EchoView::ParasternalLong: return "plax";
    case EchoView::Apical4: return "a4c";
    case EchoView::Apical2: return "a2c";
    }
    return "acquired";
}

std::optional<EchoView> parseEchoView(std::string_view name) {
    for (EchoView v : kEchoViews)
        if (name == echoViewName(v)) return v;
    return std::nullopt;
}

dmat3 echoViewAxes(const VolumeGeometry& reference, EchoView view) {
    const int k = sliceAxis(reference).value_or(2);
    const dvec3 columns = glm::normalize(reference.direction[(k + 1) % 3]);
    const dvec3 rows = glm::normalize(reference.direction[(k + 2) % 3]);
    if (view == EchoView::Acquired) {
        // The acquired slice plane as the MR shows it: its lower-index in-plane axis to the right.
        const dvec3 u = glm::normalize(reference.direction[k == 0 ? 1 : 0]);
        const dvec3 v = glm::normalize(reference.direction[k == 2 ? 1 : 2]);
        return frame(u, glm::normalize(v - glm::dot(v, u) * u));
    }
    dvec3 longAxis = glm::normalize(reference.direction[k]);
    if (glm::dot(longAxis, kBaseward) < 0.0) longAxis = -longAxis;
    const dvec3 posterior = inPlane(kPosterior, longAxis, rows);
    const dvec3 septalLine = inPlane(kRightToLeftVentricle, longAxis, columns);
    switch (view) {
    case EchoView::ParasternalShort: {
        // In the short-axis plane, square to the depth: the side towards the patient's left.
        dvec3 left = glm::cross(longAxis, posterior);
        if (glm::dot(left, kLeft) < 0.0) left = -left;
        return frame(left, posterior);
    }
    case EchoView::ParasternalLong: return frame(longAxis, posterior);
    case EchoView::Apical4: return frame(septalLine, longAxis);
    case EchoView::Apical2: {
        dvec3 anterior = glm::cross(longAxis, septalLine);
        if (glm::dot(anterior, -kPosterior) < 0.0) anterior = -anterior;
        return frame(anterior, longAxis);
    }
    case EchoView::Acquired: break;
    }
    return frame(columns, rows);
}

dvec3 placementCentre(const VolumeGeometry& image, const Sector* fan) {
    const dvec2 spacing(image.spacing);
    const dvec2 size = dvec2(image.dims.x, image.dims.y) * spacing;  // mm, pixel edge to edge
    dvec2 mm = 0.5 * size - 0.5 * spacing;                           // the centre, from pixel (0, 0)'s centre
    if (fan && fan->enabled) {
        const dvec2 apex = fanApex(*fan, {image.dims.x, image.dims.y}) * spacing;
        const double t = glm::radians(fan->tiltDegrees);
        const dvec2 axis(std::sin(t), std::cos(t));
        // How far the axis runs inside the image from the apex (a far radius past the image is clipped by it).
        double exit = 1e9;
        for (int c = 0; c < 2; ++c) {
            const double lo = -0.5 * spacing[c], hi = size[c] - 0.5 * spacing[c];
            if (axis[c] > 1e-9) exit = std::min(exit, (hi - apex[c]) / axis[c]);
            else if (axis[c] < -1e-9) exit = std::min(exit, (lo - apex[c]) / axis[c]);
        }
        const double far = std::clamp(fan->farMm, 0.0, std::max(exit, 0.0));
        const double near = std::clamp(fan->nearMm, 0.0, far);
        mm = apex + axis * (0.5 * (near + far));
    }
    return image.origin + image.direction * dvec3(mm, 0.0);
}

dmat4 placePlane(const VolumeGeometry& image, const Sector* fan, const VolumeGeometry& reference, const dvec3& centre,
                 EchoView view) {
    // The image's own axes (its geometry's direction columns) onto the view's.
    const dmat3 rotation = echoViewAxes(reference, view) * glm::transpose(image.direction);
    const dvec3 from = placementCentre(image, fan);
    dmat4 m(rotation);
    m[3] = dvec4(centre - rotation * from, 1.0);
    return m;
}

}  // namespace phasecast::fusion

#include "fusion/Scene.h"
#include "fusion/Views.h"

namespace phasecast::fusion {

bool unplacedGeometry(const VolumeGeometry& g) { return g.origin == dvec3(0.0) && g.direction == dmat3(1.0); }

bool needsPlacement(const PlaneLayer& p) {
    // A registration places it too: sessions saved before planes were placed hold the nudges
    // that brought such a plane from the world origin into the heart.
    return p.worldFromImage.empty() && !p.tracking.enabled && p.registration.isIdentity() && p.images &&
           p.images->isPlanar() && unplacedGeometry(p.images->geometry);
}

void placePlaneAtCursor(Scene& scene, std::size_t plane, EchoView view) {
    PlaneLayer& p = scene.planes.at(plane);
    if (!p.images) return;
    VolumeGeometry reference;  // identity axes without a volume
    const bool hasVolume = !scene.volumes.empty() && scene.volumes[0].sequence;
    if (hasVolume) reference = scene.volumes[0].sequence->geometry;
    // The cursor without this plane: the reference's centre must not move with the plane it places.
    dvec3 centre(0.0);
    if (scene.workspace.cursor) centre = scene.workspace.cursor->world;
    else if (hasVolume) centre = centredCursor(scene).world;
    const Sector* fan = p.sector == SectorMode::Fan ? &p.fan : nullptr;
    // In the modality's world: the plane as registered (at phase 0) lies on the cursor.
    p.worldFromImage = {glm::inverse(p.registration.at(0.0)) * placePlane(p.images->geometry, fan, reference, centre, view)};
}

}  // namespace phasecast::fusion
