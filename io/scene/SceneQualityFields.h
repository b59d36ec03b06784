// The picture-quality fields of a scene file, read and written in one place: a volume's
// "shading", any layer's own "clipping" (clip planes and crop box), the clip-plane and crop-box
// objects the scene's own "clipPlanes" and "cropBox" use too, and the render "mode". Every field
// is optional: files without them load with the defaults (docs/SCENE_FORMAT.md).
#pragma once

#include "fusion/Scene.h"
#include "io/JsonFields.h"

#include <string>
#include <vector>

namespace phasecast::io {

// Reading (each marks its keys as read, errors name the JSON path).
std::vector<fusion::ClipPlane> readClipPlanes(JsonObject& owner, const std::string& key);
fusion::CropBox readCropBox(JsonObject& owner, const std::string& key, const fusion::CropBox& fallback);
void readShading(JsonObject& volume, fusion::Shading& shading);
void readLayerClipping(JsonObject& layer, fusion::LayerClipping& clipping);

// Writing.
OrderedJson clipPlanesJson(const std::vector<fusion::ClipPlane>& planes);
OrderedJson cropBoxJson(const fusion::CropBox& box);
// Adds "shading" to a volume's object unless it is the default (off, default terms).
void writeShading(OrderedJson& volume, const fusion::Shading& shading);
// Adds "clipping" to a layer's object when the layer has any planes or an enabled crop box.
void writeLayerClipping(OrderedJson& layer, const fusion::LayerClipping& clipping);

}  // namespace phasecast::io
