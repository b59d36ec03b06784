#include "fusion/MeasurementViews.h"

#include "fusion/LandmarkMarkers.h"
#include "fusion/PhaseMapping.h"
#include "fusion/RayPick.h"

#include <cmath>

namespace phasecast::fusion {

double shownReferencePhase(const Scene& scene, const SceneFrame& frame) {
    const VolumeSequence* reference = scene.referenceSequence();
    if (!reference || reference->framePhases.empty()) return frame.phase;
    return reference->framePhases[nearestFrame(reference->framePhases, frame.phase)];
}

namespace {

std::optional<dvec2> projected(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                               const std::optional<SliceGeometry>& geometry, ivec2 size, const dvec3& world) {
    if (!geometry) return projectToPicture(camera, size, world);
    if (std::abs(geometry->distance(world)) > 0.5 * sliceSpacingMm(scene, frame, geometry->normal())) return std::nullopt;
    return geometry->pixelAt(world);
}

}  // namespace

std::optional<MeasurementOverlay> measurementOverlay(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                                                     const std::optional<SliceGeometry>& geometry, ivec2 size,
                                                     const Measurement& m) {
    if (size.x < 1 || size.y < 1) return std::nullopt;
    const MeasurementPoints* set = pointsAtPhase(m, shownReferencePhase(scene, frame));
    if (!set || set->points.size() != measurementPointCount(m.kind)) return std::nullopt;
    MeasurementOverlay o;
    o.kind = m.kind;
    o.label = measurementLabel(m, measurementValue(m.kind, *set));
    for (const dvec3& p : set->points)
        if (auto pixel = projected(scene, frame, camera, geometry, size, p)) o.pixels.push_back(*pixel);
    if (o.pixels.size() != set->points.size()) return std::nullopt;
    return o;
}

std::vector<MeasurementOverlay> measurementOverlays(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                                                    const std::optional<SliceGeometry>& geometry, ivec2 size) {
    std::vector<MeasurementOverlay> out;
    for (const Measurement& m : scene.measurements)
        if (auto o = measurementOverlay(scene, frame, camera, geometry, size, m)) out.push_back(std::move(*o));
    return out;
}

std::optional<dvec3> pointOnData(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                                 const std::optional<SliceGeometry>& geometry, ivec2 size, dvec2 pixel) {
    if (geometry) return geometry->worldAt(pixel);
    if (scene.volumes.empty()) return std::nullopt;
    // rayThroughPixel takes a pixel's index and aims at its centre; `pixel` is a continuous
    // position (as projectToPicture gives and a mouse reports), so the ray goes through it exactly.
    const auto hit = pickVolume(scene, frame, 0, rayThroughPixel(camera, size, pixel - dvec2(0.5)));
    if (!hit) return std::nullopt;
    return hit->world;
}

}  // namespace phasecast::fusion
