#include "fusion/Views.h"

#include "fusion/VolumePadding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace phasecast::fusion {

namespace {

struct NamedKind {
    const char* name;
    ViewKind kind;
};
constexpr NamedKind kinds[] = {{"3d", ViewKind::ThreeD},         {"axial", ViewKind::Axial},
                               {"coronal", ViewKind::Coronal},   {"sagittal", ViewKind::Sagittal},
                               {"oblique", ViewKind::Oblique},   {"acquired", ViewKind::Acquired}};

// Screen right and up of the fixed patient-axis views (see the header for the conventions).
void patientAxes(ViewKind kind, dvec3& right, dvec3& up) {
    switch (kind) {
    case ViewKind::Axial: right = {1, 0, 0}, up = {0, -1, 0}; return;
    case ViewKind::Coronal: right = {1, 0, 0}, up = {0, 0, 1}; return;
    case ViewKind::Sagittal: right = {0, 1, 0}, up = {0, 0, 1}; return;
    default: break;
    }
    throw std::invalid_argument("not a patient-axis view");
}

// Screen axes of an oblique view: `up` projected onto the plane of `normal` (another axis
// when they are parallel), right = up x normal so that right x up points at the viewer.
void obliqueAxes(const ViewState& view, dvec3& right, dvec3& up) {
    const dvec3 n = glm::normalize(view.obliqueNormal);
    dvec3 u = view.obliqueUp - glm::dot(view.obliqueUp, n) * n;
    if (glm::length(u) < 1e-6) u = dvec3(0, 1, 0) - n.y * n;
    if (glm::length(u) < 1e-6) u = dvec3(1, 0, 0) - n.x * n;
    up = glm::normalize(u);
    right = glm::normalize(glm::cross(up, n));
}

// mm per pixel that fits the box [lo, hi] seen along the screen axes into `size`.
double fittedMmPerPixel(const dvec3& lo, const dvec3& hi, const dvec3& right, const dvec3& up, ivec2 size) {
    const dvec3 mid = 0.5 * (lo + hi);
    double r = 0.0, u = 0.0;
    for (int i = 0; i < 8; ++i) {
        const dvec3 p(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
        r = std::max(r, std::abs(glm::dot(p - mid, right)));
        u = std::max(u, std::abs(glm::dot(p - mid, up)));
    }
    // A small margin so that the volume's edge is seen as an edge.
    return 1.04 * std::max(2.0 * r / size.x, 2.0 * u / size.y);
}

}  // namespace

std::string ViewSpec::name() const {
    if (kind == ViewKind::Plane) return "plane:" + std::to_string(plane);
    for (const auto& k : kinds)
        if (k.kind == kind) return k.name;
    return "?";
}

std::string ViewSpec::fileName() const {
    std::string n = name();
    std::replace(n.begin(), n.end(), ':', '-');
    return n;
}

std::optional<ViewSpec> ViewSpec::parse(const std::string& name) {
    for (const auto& k : kinds)
        if (name == k.name) return ViewSpec{k.kind, 0};
    for (const char* prefix : {"plane:", "plane-"}) {
        const std::string p(prefix);
        if (name.size() > p.size() && name.compare(0, p.size(), p) == 0) {
            const std::string digits = name.substr(p.size());
            if (digits.size() > 2 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
                return std::nullopt;
            return ViewSpec{ViewKind::Plane, std::stoi(digits)};
        }
    }
    return std::nullopt;
}

std::vector<ViewSpec> parseViewList(const std::string& list) {
    std::vector<ViewSpec> views;
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto v = ViewSpec::parse(item);
        if (!v)
            throw std::invalid_argument("'" + item + "' is not a view (3d, plane:N, axial, coronal, sagittal, oblique, acquired)");
        views.push_back(*v);
    }
    if (views.empty()) throw std::invalid_argument("no view given");
    return views;
}

dvec3 SliceGeometry::worldAt(dvec2 pixel) const {
    const dvec2 fromCentre = pixel - 0.5 * dvec2(size);
    return centre + (fromCentre.x * mmPerPixel) * right - (fromCentre.y * mmPerPixel) * up;
}

dvec2 SliceGeometry::pixelAt(const dvec3& world) const {
    const dvec3 d = world - centre;
    return 0.5 * dvec2(size) + dvec2(glm::dot(d, right), -glm::dot(d, up)) / mmPerPixel;
}

dvec3 SliceGeometry::topLeftCorner() const { return worldAt(dvec2(0.0)); }

std::optional<dmat4> referenceWorldFromIndex(const Scene& scene, const SceneFrame& frame) {
    for (const VolumeAtPhase& v : frame.volumes) {
        const VolumeSequence& s = *scene.volumes[v.layer].sequence;
        dmat4 textureFromIndex(1.0);
        for (int c = 0; c < 3; ++c) textureFromIndex[c][c] = 1.0 / s.geometry.dims[c];
        textureFromIndex[3] = dvec4(0.5 / dvec3(s.geometry.dims), 1.0);
        return glm::inverse(v.textureFromWorld) * textureFromIndex;
    }
    return std::nullopt;
}

// What slice views fit: the reference volume's box (the first visible volume), else the
// scene's bounds. Ultrasound planes often reach far beyond the MR; fitting them would shrink
// the anatomy. Of a sparse volume (a 3D ultrasound sector in zero padding), the box of its
// signal, as the default camera frames it.
std::pair<dvec3, dvec3> sliceFitBounds(const Scene& scene, const SceneFrame& frame) {
    if (frame.volumes.empty()) return scene.worldBounds();
    const VolumeAtPhase& reference = frame.volumes[0];
    dmat4 worldFromBox = glm::inverse(reference.textureFromWorld);  // the unit cube: the whole grid
    const std::shared_ptr<const VolumeSequence>& sequence = scene.volumes[reference.layer].sequence;
    if (const auto signal = signalBounds(sequence)) {
        const auto [slo, shi] = *signal;
        worldFromBox = worldFromBox * sequence->geometry.textureFromWorld() * glm::translate(dmat4(1.0), slo) *
                       glm::scale(dmat4(1.0), shi - slo);
    }
    dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (int i = 0; i < 8; ++i) {
        const dvec3 p = transformPoint(worldFromBox, dvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return {lo, hi};
}

WorldCursor centredCursor(const Scene& scene) {
    const auto [lo, hi] = sliceFitBounds(scene, frameAt(scene, 0.0));
    return {0.5 * (lo + hi)};
}

int acquiredSlice(const Scene& scene, const SceneFrame& frame, const WorldCursor& cursor) {
    const auto worldFromIndex = referenceWorldFromIndex(scene, frame);
    if (!worldFromIndex) return 0;
    const int slices = scene.volumes[frame.volumes[0].layer].sequence->geometry.dims.z;
    const double k = transformPoint(glm::inverse(*worldFromIndex), cursor.world).z;
    return std::clamp(int(std::lround(k)), 0, slices - 1);
}

SliceGeometry sliceGeometry(const Scene& scene, const SceneFrame& frame, const ViewState& view,
                            const WorldCursor& cursor, ivec2 size) {
    if (size.x < 1 || size.y < 1) throw std::invalid_argument("a view needs at least one pixel");
    SliceGeometry g;
    g.size = size;
    const auto [lo, hi] = sliceFitBounds(scene, frame);
    dvec3 through = cursor.world;  // a point of the slice plane
    switch (view.spec.kind) {
    case ViewKind::ThreeD: throw std::invalid_argument("the 3d view has no slice geometry");
    case ViewKind::Plane: {
        const auto it = std::find_if(frame.planes.begin(), frame.planes.end(),
                                     [&](const PlaneAtPhase& p) { return int(p.layer) == view.spec.plane; });
        if (it == frame.planes.end())
            throw std::invalid_argument("view " + view.spec.name() + ": no visible ultrasound plane " +
                                        std::to_string(view.spec.plane));
        const dmat4& m = it->worldFromTexture;
        const dvec3 u(m[0]), v(m[1]);
        g.right = glm::normalize(u);
        g.up = -glm::normalize(v - glm::dot(v, g.right) * g.right);  // image rows run down
        g.centre = transformPoint(m, dvec3(0.5, 0.5, 0.5)) + g.right * view.panMm.x + g.up * view.panMm.y;
        g.mmPerPixel = std::max(glm::length(u) / size.x, glm::length(v) / size.y) / std::max(view.zoom, 1e-3);
        return g;
    }
    case ViewKind::Axial:
    case ViewKind::Coronal:
    case ViewKind::Sagittal: patientAxes(view.spec.kind, g.right, g.up); break;
    case ViewKind::Oblique: obliqueAxes(view, g.right, g.up); break;
    case ViewKind::Acquired: {
        const auto worldFromIndex = referenceWorldFromIndex(scene, frame);
        if (!worldFromIndex) {
            patientAxes(ViewKind::Axial, g.right, g.up);
            break;
        }
        const dmat4& m = *worldFromIndex;
        g.right = glm::normalize(dvec3(m[0]));
        const dvec3 down(m[1]);
        g.up = -glm::normalize(down - glm::dot(down, g.right) * g.right);
        // The plane through the centre of the cursor's slice.
        const dvec3 index = transformPoint(glm::inverse(m), cursor.world);
        through = transformPoint(m, dvec3(index.x, index.y, acquiredSlice(scene, frame, cursor)));
        break;
    }
    }
    const dvec3 n = glm::normalize(glm::cross(g.right, g.up));
    const dvec3 mid = 0.5 * (lo + hi);
    // Centred on the scene, not on the cursor: clicking moves the crosshair, not the picture.
    g.centre = mid + glm::dot(through - mid, n) * n + g.right * view.panMm.x + g.up * view.panMm.y;
    g.mmPerPixel = fittedMmPerPixel(lo, hi, g.right, g.up, size) / std::max(view.zoom, 1e-3);
    return g;
}

WorldCursor clickCursor(const SliceGeometry& geometry, dvec2 pixel) { return {geometry.worldAt(pixel)}; }

WorldCursor scrollCursor(const Scene& scene, const SceneFrame& frame, const ViewState& view,
                         const SliceGeometry& geometry, const WorldCursor& cursor, int steps) {
    if (view.spec.kind == ViewKind::Plane || view.spec.kind == ViewKind::ThreeD || steps == 0) return cursor;
    const auto worldFromIndex = referenceWorldFromIndex(scene, frame);
    const dvec3 n = geometry.normal();
    if (view.spec.kind == ViewKind::Acquired && worldFromIndex) {
        const dmat4 indexFromWorld = glm::inverse(*worldFromIndex);
        dvec3 index = transformPoint(indexFromWorld, cursor.world);
        const int slices = scene.volumes[frame.volumes[0].layer].sequence->geometry.dims.z;
        // Screen normal points at the viewer, i.e. along -k or +k depending on the grid's
        // handedness; a step "into the screen" is one slice along -normal.
        const double towardsViewer = glm::dot(glm::normalize(dvec3((*worldFromIndex)[2])), n) >= 0.0 ? 1.0 : -1.0;
        index.z = std::clamp(double(acquiredSlice(scene, frame, cursor)) + towardsViewer * steps, 0.0, double(slices - 1));
        return {transformPoint(*worldFromIndex, index)};
    }
    return {cursor.world + n * (sliceSpacingMm(scene, frame, n) * steps)};
}

double sliceSpacingMm(const Scene& scene, const SceneFrame& frame, const dvec3& normal) {
    const auto worldFromIndex = referenceWorldFromIndex(scene, frame);
    if (!worldFromIndex) return 1.0;
    const dvec3 n = glm::normalize(normal);
    // Along the normal, the nearest grid step: an axis at angle a to it advances |axis| / cos a.
    double step = std::numeric_limits<double>::max();
    for (int c = 0; c < 3; ++c) {
        const dvec3 axis((*worldFromIndex)[c]);
        const double along = std::abs(glm::dot(glm::normalize(axis), n));
        if (along > 1e-6) step = std::min(step, glm::length(axis) / along);
    }
    return step;
}

std::optional<PixelSegment> planeIntersection(const SceneFrame& frame, std::size_t planeInFrame,
                                              const SliceGeometry& geometry) {
    const dmat4& m = frame.planes.at(planeInFrame).worldFromTexture;
    const dvec3 corner[4] = {transformPoint(m, {0, 0, 0.5}), transformPoint(m, {1, 0, 0.5}),
                             transformPoint(m, {1, 1, 0.5}), transformPoint(m, {0, 1, 0.5})};
    double d[4];
    for (int i = 0; i < 4; ++i) d[i] = geometry.distance(corner[i]);
    if (std::all_of(std::begin(d), std::end(d), [](double x) { return std::abs(x) < 1e-9; })) return std::nullopt;
    std::vector<dvec3> hits;
    for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4;
        if (d[i] == 0.0) hits.push_back(corner[i]);
        if ((d[i] < 0.0 && d[j] > 0.0) || (d[i] > 0.0 && d[j] < 0.0))
            hits.push_back(corner[i] + (corner[j] - corner[i]) * (d[i] / (d[i] - d[j])));
    }
    if (hits.size() < 2) return std::nullopt;
    // Two crossings for a rectangle cut by a plane; with corners on the plane, the farthest pair.
    PixelSegment best;
    double longest = -1.0;
    for (std::size_t i = 0; i < hits.size(); ++i)
        for (std::size_t j = i + 1; j < hits.size(); ++j) {
            const double l = glm::length(hits[i] - hits[j]);
            if (l > longest) longest = l, best = {geometry.pixelAt(hits[i]), geometry.pixelAt(hits[j])};
        }
    if (longest <= 0.0) return std::nullopt;
    return best;
}

}  // namespace phasecast::fusion
