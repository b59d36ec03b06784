// Where the scene's landmark pairs appear in each view: the one projection of world points into
// a 3D view's picture (the inverse of RayPick's rayThroughPixel) and into a slice or plane view
// (SliceGeometry::pixelAt), and which landmarks a slice view shows (those within half a slice of
// its plane). The annotation layer draws the markers from this; the viewer's clicks place points
// through the inverses (rayThroughPixel, SliceGeometry::worldAt), so that a point placed at a
// pixel is drawn at that pixel.
#pragma once

#include "fusion/Camera.h"
#include "fusion/SceneFrame.h"
#include "fusion/Views.h"

#include <optional>
#include <string>
#include <vector>

namespace phasecast::fusion {

// The picture position of a world point in a 3D view of `size` pixels through `camera`: the
// continuous coordinates of a picture (rows top-down, pixel (i, j) covers [i, i+1) x [j, j+1)),
// so that rayThroughPixel(camera, size, floor(p)) passes through the point. Nothing when the
// point is behind the eye (or on its plane).
std::optional<dvec2> projectToPicture(const Camera& camera, ivec2 size, const dvec3& world);

// A landmark's point in the reference world: the reference point as stored, the moving point
// through its modality's registration at the pair's phase. Nothing when the scene has no
// modality of that name.
std::optional<dvec3> movingPointInWorld(const Scene& scene, const SceneLandmark& landmark);

// One marker to draw: a point of pair `number` (1-based, counted per moving modality as the
// viewer's table counts them), on the reference or on the moving modality.
struct LandmarkMarker {
    int number = 1;
    bool reference = true;    // the reference (MR) point, else the moving modality's
    bool target = false;      // held out of the fit (TRE)
    bool otherPhase = false;  // placed at another reference frame than the one shown
    dvec3 world{0.0};
    dvec2 pixel{0.0};         // in the view's picture (continuous, rows top-down)
};

// Where `marker` (its world point set) goes in one view: `pixel` set, or nothing where
// landmarkMarkers would leave it out (below). For points not in the scene's landmarks, such as
// the reference point of a pair being placed.
std::optional<LandmarkMarker> markerInView(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                                           const std::optional<SliceGeometry>& geometry, ivec2 size, LandmarkMarker marker);

// The markers of every landmark of the scene in one view of `size` pixels at this frame:
// a 3D view (`geometry` empty) projects through `camera` and leaves out points behind the eye;
// a slice or plane view (its geometry) shows the points within half a slice (Views.h: sliceSpacingMm) of
// its plane, projected onto it. Markers outside the picture are left out.
std::vector<LandmarkMarker> landmarkMarkers(const Scene& scene, const SceneFrame& frame, const Camera& camera,
                                            const std::optional<SliceGeometry>& geometry, ivec2 size);

}  // namespace phasecast::fusion
