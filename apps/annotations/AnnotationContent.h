// A 3D view's annotations from the scene at one phase: screen axes from the camera, the phase
// and time in the heart cycle, each visible modality's frame, the ED/ES tag, the legend.
#pragma once

#include "annotations/Annotations.h"

#include "fusion/Scene.h"
#include "fusion/SceneFrame.h"

namespace phasecast::annotations {

// One heart cycle in ms: from the R peaks when the scene has them (their mean interval), else
// from the heart rate.
double cycleMilliseconds(const fusion::Playback& playback);

// Phase, time, frames, ED/ES and legend of the scene at `frame` (no orientation).
ViewAnnotations sceneAnnotations(const fusion::Scene& scene, const fusion::SceneFrame& frame);
// The same with the orientation of a 3D view through `camera`.
ViewAnnotations annotations3d(const fusion::Scene& scene, const fusion::SceneFrame& frame, const fusion::Camera& camera);

}  // namespace phasecast::annotations
