#include "io/scene/SceneWorkspace.h"

#include "io/InputError.h"
#include "io/scene/SceneEnums.h"

namespace phasecast::io {

using namespace fusion;

namespace {

LayerSliceStyle readStyle(JsonObject& o, LayerSliceStyle s) {
    s.window = o.numberIn("window", s.window, 0.0, 1e12);
    s.level = o.number("level", s.level);
    s.colorMap = readColourMap(o, "colorMap", s.colorMap);
    s.opacity = o.numberIn("opacity", s.opacity, 0.0, 1.0);
    s.mode = *parseOverlayMode(
        o.choice("overlay", overlayModeName(s.mode), {"blend", "checkerboard", "fusion", "edges", "swipe", "flicker"}));
    s.checkerMm = o.numberIn("checkerMm", s.checkerMm, 0.0, 1e4, true);
    s.swipe = o.numberIn("swipe", s.swipe, 0.0, 1.0);
    s.flickerHz = o.numberIn("flickerHz", s.flickerHz, 0.0, 100.0, true);
    o.rejectUnknownKeys();
    return s;
}

OrderedJson styleToJson(const LayerSliceStyle& s) {
    return {{"window", s.window},       {"level", s.level},       {"colorMap", s.colorMap},
            {"opacity", s.opacity},     {"overlay", overlayModeName(s.mode)},
            {"checkerMm", s.checkerMm}, {"swipe", s.swipe},       {"flickerHz", s.flickerHz}};
}

ViewState readViewState(JsonObject& o, const Scene& scene) {
    ViewState v;
    const std::string name = o.requireString("view");
    const auto spec = ViewSpec::parse(name);
    if (!spec) o.fail("view", "expected 3d, plane:N, axial, coronal, sagittal, oblique or acquired, found \"" + name + "\"");
    if (spec->kind == ViewKind::Plane && spec->plane >= int(scene.planes.size()))
        o.fail("view", "the scene has " + std::to_string(scene.planes.size()) + " plane modalities, found \"" + name + "\"");
    v.spec = *spec;
    v.zoom = o.numberIn("zoom", v.zoom, 0.0, 1000.0, true);
    const std::vector<double> pan = o.numbers("panMm");
    if (!pan.empty() && pan.size() != 2) o.fail("panMm", "expected two numbers (mm right, mm up)");
    if (pan.size() == 2) v.panMm = {pan[0], pan[1]};
    v.obliqueNormal = o.vec3("normal", v.obliqueNormal);
    v.obliqueUp = o.vec3("up", v.obliqueUp);
    if (glm::length(v.obliqueNormal) == 0.0) o.fail("normal", "expected a non-zero normal");
    o.rejectUnknownKeys();
    return v;
}

template <typename Read>
void readArray(JsonObject& o, const std::string& key, std::size_t max, const std::string& what, Read read) {
    const Json* a = o.find(key);
    if (!a) return;
    jsonArray(*a, o.file(), o.pointer(key));
    if (a->size() > max) o.fail(key, "expected at most " + std::to_string(max) + " entries (" + what + ")");
    for (std::size_t i = 0; i < a->size(); ++i) {
        JsonObject item((*a)[i], o.file(), childPointer(o.pointer(key), i));
        read(item, i);
    }
}

}  // namespace

void readWorkspace(JsonObject& root, Scene& scene) {
    std::optional<JsonObject> o = root.optionalObject("workspace");
    if (!o) return;
    Workspace& w = scene.workspace;
    const std::string layout = o->choice("layout", layoutName(w.layout), {"1", "1x2", "2x2", "1+3", "plane", "cardiac"});
    w.layout = *parseLayout(layout);
    readArray(*o, "views", layoutSlots(w.layout), "one per slot of the layout",
              [&](JsonObject& v, std::size_t) { w.views.push_back(readViewState(v, scene)); });
    if (o->has("cursor")) w.cursor = WorldCursor{o->vec3("cursor", dvec3(0.0))};
    w.crosshair = o->boolean("crosshair", w.crosshair);
    w.intersectionLines = o->boolean("intersectionLines", w.intersectionLines);
    readArray(*o, "volumeStyles", scene.volumes.size(), "one per volume modality, in order",
              [&](JsonObject& s, std::size_t i) { editVolumeStyle(w, i) = readStyle(s, volumeStyle(w, i)); });
    readArray(*o, "planeStyles", scene.planes.size(), "one per plane modality, in order",
              [&](JsonObject& s, std::size_t i) { editPlaneStyle(w, i) = readStyle(s, planeStyle(w, i)); });
    o->rejectUnknownKeys();
}

void writeWorkspace(const Scene& scene, OrderedJson& root) {
    const Workspace& w = scene.workspace;
    OrderedJson o = OrderedJson::object();
    o["layout"] = layoutName(w.layout);
    OrderedJson views = OrderedJson::array();
    for (const ViewState& v : w.views) {
        OrderedJson j = {{"view", v.spec.name()}, {"zoom", v.zoom}, {"panMm", {v.panMm.x, v.panMm.y}}};
        if (v.spec.kind == ViewKind::Oblique) {
            j["normal"] = toJson(v.obliqueNormal);
            j["up"] = toJson(v.obliqueUp);
        }
        views.push_back(j);
    }
    o["views"] = views;
    if (w.cursor) o["cursor"] = toJson(w.cursor->world);
    o["crosshair"] = w.crosshair;
    o["intersectionLines"] = w.intersectionLines;
    OrderedJson volumes = OrderedJson::array(), planes = OrderedJson::array();
    for (std::size_t i = 0; i < scene.volumes.size(); ++i) volumes.push_back(styleToJson(volumeStyle(w, i)));
    for (std::size_t i = 0; i < scene.planes.size(); ++i) planes.push_back(styleToJson(planeStyle(w, i)));
    o["volumeStyles"] = volumes;
    o["planeStyles"] = planes;
    root["workspace"] = o;
}

}  // namespace phasecast::io
