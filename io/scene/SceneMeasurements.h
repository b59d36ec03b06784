// The "measurements" of a scene file: distances and angles (fusion/Measurements.h), so that a
// session keeps them. Optional: files without it load as before.
//
//   "measurements": [ { "name": "LV", "kind": "distance", "points": [[x, y, z], [x, y, z]] },
//                     { "name": "LV ED-ES", "kind": "distance",
//                       "phases": [ { "phase": 0.0, "points": [[x, y, z], [x, y, z]] }, ... ] } ]
#pragma once

#include "fusion/Scene.h"
#include "io/JsonFields.h"

namespace phasecast::io {

OrderedJson measurementsToJson(const std::vector<fusion::Measurement>& measurements);
// Reads root's optional "measurements" into scene.measurements. Throws InputError naming the
// pointer.
void readSceneMeasurements(JsonObject& root, fusion::Scene& scene);

}  // namespace phasecast::io
