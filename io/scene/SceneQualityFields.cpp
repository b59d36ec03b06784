#include "io/scene/SceneQualityFields.h"

namespace phasecast::io {

using namespace fusion;

std::vector<ClipPlane> readClipPlanes(JsonObject& owner, const std::string& key) {
    std::vector<ClipPlane> out;
    const Json* planes = owner.find(key);
    if (!planes) return out;
    jsonArray(*planes, owner.file(), owner.pointer(key));
    for (std::size_t i = 0; i < planes->size(); ++i) {
        JsonObject p((*planes)[i], owner.file(), childPointer(owner.pointer(key), i));
        ClipPlane clip;
        clip.point = p.vec3("point", clip.point);
        clip.normal = p.vec3("normal", clip.normal);
        if (glm::length(clip.normal) == 0.0) p.fail("normal", "expected a non-zero normal");
        clip.enabled = p.boolean("enabled", clip.enabled);
        p.rejectUnknownKeys();
        out.push_back(clip);
    }
    return out;
}

CropBox readCropBox(JsonObject& owner, const std::string& key, const CropBox& fallback) {
    CropBox box = fallback;
    std::optional<JsonObject> b = owner.optionalObject(key);
    if (!b) return box;
    box.lo = b->vec3("lo", box.lo);
    box.hi = b->vec3("hi", box.hi);
    box.enabled = b->boolean("enabled", box.enabled);
    for (int c = 0; c < 3; ++c)
        if (box.lo[c] > box.hi[c]) b->fail("hi", "expected hi >= lo on every axis");
    b->rejectUnknownKeys();
    return box;
}

void readShading(JsonObject& volume, Shading& s) {
    std::optional<JsonObject> o = volume.optionalObject("shading");
    if (!o) return;
    s.enabled = o->boolean("enabled", true);
    s.ambient = o->numberIn("ambient", s.ambient, 0.0, 1.0);
    s.diffuse = o->numberIn("diffuse", s.diffuse, 0.0, 1.0);
    s.specular = o->numberIn("specular", s.specular, 0.0, 1.0);
    s.shininess = o->numberIn("shininess", s.shininess, 0.0, 1000.0, true);
    o->rejectUnknownKeys();
}

void readLayerClipping(JsonObject& layer, LayerClipping& clipping) {
    std::optional<JsonObject> o = layer.optionalObject("clipping");
    if (!o) return;
    clipping.planes = readClipPlanes(*o, "clipPlanes");
    clipping.cropBox = readCropBox(*o, "cropBox", clipping.cropBox);
    o->rejectUnknownKeys();
}

OrderedJson clipPlanesJson(const std::vector<ClipPlane>& planes) {
    OrderedJson clips = OrderedJson::array();
    for (const ClipPlane& p : planes) clips.push_back({{"point", toJson(p.point)}, {"normal", toJson(p.normal)}, {"enabled", p.enabled}});
    return clips;
}

OrderedJson cropBoxJson(const CropBox& box) {
    return {{"lo", toJson(box.lo)}, {"hi", toJson(box.hi)}, {"enabled", box.enabled}};
}

void writeShading(OrderedJson& volume, const Shading& s) {
    const Shading d;
    if (!s.enabled && s.ambient == d.ambient && s.diffuse == d.diffuse && s.specular == d.specular && s.shininess == d.shininess)
        return;
    volume["shading"] = {{"enabled", s.enabled}, {"ambient", s.ambient}, {"diffuse", s.diffuse},
                         {"specular", s.specular}, {"shininess", s.shininess}};
}

void writeLayerClipping(OrderedJson& layer, const LayerClipping& clipping) {
    if (clipping.planes.empty() && !clipping.cropBox.enabled) return;
    OrderedJson o = OrderedJson::object();
    if (!clipping.planes.empty()) o["clipPlanes"] = clipPlanesJson(clipping.planes);
    if (clipping.cropBox.enabled) o["cropBox"] = cropBoxJson(clipping.cropBox);
    layer["clipping"] = o;
}

}  // namespace phasecast::io
