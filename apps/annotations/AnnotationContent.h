// A 3D view's annotations from the scene at one phase: screen axes from the camera, the phase
// and time in the heart cycle, each visible modality's frame, the ED/ES tag, the legend.
#pragma once

#include "annotations/Annotations.h"

#include "fusion/Scene.h"
#include "fusion/SceneFrame.h"
#include "fusion/ViewSpec.h"
#include "fusion/Views.h"

#include <optional>

#include <string>

namespace phasecast::annotations {

// One heart cycle in ms: from the R peaks when the scene has them (their mean interval), else
// from the heart rate.
double cycleMilliseconds(const fusion::Playback& playback);
// Whether the scene's cycle is its reference clip's length taken as one cycle: the playback runs
// at the reference's assumed cycle (VolumeSequence::cycleAssumed), not at R peaks or another
// heart rate the scene or the user gave.
bool cycleIsAssumed(const fusion::Scene& scene);

// Phase, time, frames, ED/ES and legend of the scene at `frame` (no orientation).
ViewAnnotations sceneAnnotations(const fusion::Scene& scene, const fusion::SceneFrame& frame);
// The same with the orientation of a 3D view through `camera`.
ViewAnnotations annotations3d(const fusion::Scene& scene, const fusion::SceneFrame& frame, const fusion::Camera& camera);
// A slice view: its screen axes in the world (LPS; right and up as the picture shows them) and
// its scale (mm per pixel at the view's zoom), which adds the scale bar. Slice views call this
// per view rectangle, then Annotator::draw(target, rect, ...).
ViewAnnotations annotationsForSlice(const fusion::Scene& scene, const fusion::SceneFrame& frame, const dvec3& screenRight,
                                    const dvec3& screenUp, double mmPerPixel);

// Where a slice or plane view shows data, in its own pixels (x, y, width, height, rows top-down),
// clipped to the view: the box the slice views fit (fusion::sliceFitBounds) projected on the
// slice, or a plane view's image rectangle. Nothing for a 3D view or a view off the data.
std::optional<glm::ivec4> sliceContentRect(const fusion::Scene& scene, const fusion::SceneFrame& frame,
                                           const fusion::ViewSpec& view, const fusion::SliceGeometry& geometry);

// A view's name as its title shows it: "3D", "axial", ..., "plane: " and the plane layer's name.
std::string viewTitle(const fusion::Scene& scene, const fusion::ViewSpec& spec);
// Makes `a` the annotations of one of a layout's other views (not the first): its title only
// where the first view has the phase, the frames, the ED/ES tag and the legend.
void asSecondaryView(ViewAnnotations& a, std::string title);

}  // namespace phasecast::annotations
