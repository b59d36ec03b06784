// The "workspace" object of a scene file (format version 2): layout, the view of each slot,
// the world cursor, crosshair and intersection lines, and a slice style per layer (window,
// level, colour map, opacity, overlay mode). Read and written by the scene file reader and
// writer; docs/SCENE_FORMAT.md describes it. Absent (version 1 files), the defaults hold.
#pragma once

#include "fusion/Scene.h"
#include "io/JsonFields.h"

namespace phasecast::io {

// Reads root["workspace"] when present into scene.workspace; the modalities are read already
// (plane views and styles are checked against them). Throws InputError naming the field.
void readWorkspace(JsonObject& root, fusion::Scene& scene);
void writeWorkspace(const fusion::Scene& scene, OrderedJson& root);

}  // namespace phasecast::io
