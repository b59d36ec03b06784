#include "fusion/LandmarkMarkers.h"

#include "fusion/PhaseMapping.h"

#include <cmath>
#include <map>

namespace phasecast::fusion {

std::optional<dvec2> projectToPicture(const Camera& camera, ivec2 size, const dvec3& world) {
    const RayBasis b = camera.rayBasis(double(size.x) / double(size.y));
    // The inverse of dir ~ forward + ndc.x * rightStep + ndc.y * upStep (rightStep and upStep
    // are orthogonal to forward), then ndc -> picture as rayThroughPixel maps pixel centres.
    const dvec3 d = world - b.eye;
    const double depth = glm::dot(d, b.forward);
    if (!(depth > 1e-6)) return std::nullopt;
    const double x = glm::dot(d, b.rightStep) / (glm::dot(b.rightStep, b.rightStep) * depth);
    const double y = glm::dot(d, b.upStep) / (glm::dot(b.upStep, b.upStep) * depth);
    return dvec2((x + 1.0) * 0.5 * size.x, (1.0 - y) * 0.5 * size.y);
}

std::optional<dvec3> movingPointInWorld(const Scene& scene, const SceneLandmark& landmark) {
    for (const VolumeLayer& v : scene.volumes)
        if (v.name == landmark.modality) return transformPoint(v.registration.at(landmark.phase), landmark.moving);
    for (const PlaneLayer& p : scene.planes)
        if (p.name == landmark.modality) return transformPoint(p.registration.at(landmark.phase), landmark.moving);
    return std::nullopt;
}

namespace {

// The phase of the reference frame shown at this frame: pairs placed there are "this phase".
double shownReferencePhase(const Scene& scene, const SceneFrame& frame) {
    const VolumeSequence* reference = scene.referenceSequence();
    if (!reference || reference->framePhases.empty()) return frame.phase;
    return reference->framePhases[nearestFrame(reference->framePhases, frame.phase)];
}

}  // namespace

std::optional<LandmarkMarker> markerInView(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                                           const std::optional<SliceGeometry>& geometry, ivec2 size, LandmarkMarker marker) {
    std::optional<dvec2> pixel;
    if (!geometry) pixel = projectToPicture(camera, size, marker.world);
    else if (std::abs(geometry->distance(marker.world)) <= 0.5 * sliceSpacingMm(scene, frame, geometry->normal()))
        pixel = geometry->pixelAt(marker.world);
    if (!pixel || pixel->x < 0.0 || pixel->y < 0.0 || pixel->x >= size.x || pixel->y >= size.y) return std::nullopt;
    marker.pixel = *pixel;
    return marker;
}

std::vector<LandmarkMarker> landmarkMarkers(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                                            const std::optional<SliceGeometry>& geometry, ivec2 size) {
    std::vector<LandmarkMarker> markers;
    if (scene.landmarks.empty() || size.x < 1 || size.y < 1) return markers;
    const double shown = shownReferencePhase(scene, frame);
    const auto place = [&](const LandmarkMarker& m) {
        if (auto placed = markerInView(scene, frame, camera, geometry, size, m)) markers.push_back(*placed);
    };
    std::map<std::string, int> counted;  // pairs so far, per moving modality
    for (const SceneLandmark& l : scene.landmarks) {
        LandmarkMarker m;
        m.number = ++counted[l.modality];
        m.target = l.target;
        m.otherPhase = std::abs(l.phase - shown) > 1e-9;
        m.world = l.reference;
        place(m);
        if (const auto moving = movingPointInWorld(scene, l)) {
            m.reference = false;
            m.world = *moving;
            place(m);
        }
    }
    return markers;
}

}  // namespace phasecast::fusion
