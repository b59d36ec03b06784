// Measurements in the views: where a measurement's points appear in a 3D view (projected
// through the camera, fusion/LandmarkMarkers.h) or a slice or plane view (its points within
// half a slice of the view's plane, projected onto it), with its label and value at the phase
// shown; and the world point a click at a view's pixel measures on the data: exactly that point
// of a slice or plane view (SliceGeometry::worldAt, the inverse of the drawing's pixelAt), the
// first opaque hit of the reference volume in a 3D view (fusion/RayPick.h).
#pragma once

#include "fusion/Camera.h"
#include "fusion/Measurements.h"
#include "fusion/SceneFrame.h"
#include "fusion/Views.h"

#include <optional>
#include <string>
#include <vector>

namespace phasecast::fusion {

// The phase of the reference frame shown at this frame (the nearest frame to frame.phase):
// the phase a per-phase measurement is placed at and shown at.
double shownReferencePhase(const Scene& scene, const SceneFrame& frame);

// One measurement as drawn in one view: its points at their pixels (continuous, rows top-down
// in the view), and its label ("LV 48.2 mm").
struct MeasurementOverlay {
    std::string label;
    MeasurementKind kind = MeasurementKind::Distance;
    std::vector<dvec2> pixels;  // measurementPointCount(kind) of them
};

// The scene's measurements seen in one view of `size` pixels at this frame (a 3D view when
// `geometry` is empty). A measurement is drawn where its set for the phase shown exists and
// every point projects (in front of the eye; in a slice view, within half a slice of its
// plane); points may fall outside the picture (the line is clipped where it is drawn).
std::vector<MeasurementOverlay> measurementOverlays(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                                                    const std::optional<SliceGeometry>& geometry, ivec2 size);
// One measurement (the scene's, or one being placed) as measurementOverlays draws it.
std::optional<MeasurementOverlay> measurementOverlay(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                                                     const std::optional<SliceGeometry>& geometry, ivec2 size,
                                                     const Measurement& m);

// The world point measured at `pixel` (continuous, rows top-down) of a view of `size` pixels:
// on a slice or plane view's plane (`geometry`), else the first hit of the reference volume
// along the ray through the pixel (fusion/RayPick.h pickVolume, opacity threshold 0.5).
// Nothing where a 3D ray meets nothing opaque.
std::optional<dvec3> pointOnData(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                                 const std::optional<SliceGeometry>& geometry, ivec2 size, dvec2 pixel);

}  // namespace phasecast::fusion
