// The "landmarks" of a scene file: registration landmark pairs with their phase, so that a
// session keeps them (issue 11). Optional: files without it load as before.
//
//   "landmarks": [ { "modality": "echo", "phase": 0.25, "reference": [x, y, z],
//                    "moving": [x, y, z], "target": false }, ... ]
#pragma once

#include "fusion/Scene.h"
#include "io/JsonFields.h"

namespace phasecast::io {

OrderedJson landmarksToJson(const std::vector<fusion::SceneLandmark>& landmarks);
// Reads root's optional "landmarks" into scene.landmarks; each "modality" must name one of the
// scene's non-reference layers. Throws InputError naming the pointer.
void readSceneLandmarks(JsonObject& root, fusion::Scene& scene);

}  // namespace phasecast::io
