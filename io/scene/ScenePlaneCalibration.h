// The user's calibration of a plane in a scene file, read and written in one place: the pixel
// size entered for images without one ("mmPerPixel") and the R-peak frames marked on the
// timeline with the beat that plays ("rPeakFrames", "beat"). Optional; docs/SCENE_FORMAT.md.
#pragma once

#include "fusion/PlanePlacement.h"
#include "fusion/Scene.h"
#include "io/JsonFields.h"

namespace phasecast::io {

// Marks its keys as read; errors name the JSON path. "rPeakFrames" and "framePhases" exclude
// each other (two sources of the same timing).
void readPlaneCalibration(JsonObject& plane, fusion::PlaneCalibration& calibration);
// Adds the keys that are set.
void writePlaneCalibration(OrderedJson& plane, const fusion::PlaneCalibration& calibration);

// "echoView": the standard echo view a plane without a pose of its own is laid out in when the
// scene is read (fusion/PlanePlacement.h): "acquired" (the default), "psax", "plax", "a4c",
// "a2c". Marks the key as read. Saved scenes hold the pose it gave instead.
std::optional<fusion::EchoView> readEchoView(JsonObject& plane);

// The phase the marked R peaks land on: the reference's end-diastole (set by the user, named by
// the volumes' data, or from gating; fusion/CardiacEvents), else 0. Planes do not count: their
// own marks would otherwise move themselves.
double rPeakTargetPhase(const fusion::Scene& scene);

}  // namespace phasecast::io
