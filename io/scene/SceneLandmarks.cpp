#include "io/scene/SceneLandmarks.h"

#include "io/scene/LandmarkFile.h"

namespace phasecast::io {

OrderedJson landmarksToJson(const std::vector<fusion::SceneLandmark>& landmarks) {
    OrderedJson out = OrderedJson::array();
    for (const fusion::SceneLandmark& l : landmarks)
        out.push_back({{"modality", l.modality},
                       {"phase", l.phase},
                       {"reference", toJson(l.reference)},
                       {"moving", toJson(l.moving)},
                       {"target", l.target}});
    return out;
}

void readSceneLandmarks(JsonObject& root, fusion::Scene& scene) {
    const Json* list = root.find("landmarks");
    if (!list) return;
    jsonArray(*list, root.file(), root.pointer("landmarks"));
    if (list->size() > MaxLandmarkPoints)  // the bound of every landmark file (LandmarkFile.h)
        failAt(root.file(), root.pointer("landmarks"), "at most " + std::to_string(MaxLandmarkPoints) + " landmark pairs");
    for (std::size_t i = 0; i < list->size(); ++i) {
        JsonObject o((*list)[i], root.file(), childPointer(root.pointer("landmarks"), i));
        fusion::SceneLandmark l;
        l.modality = o.requireString("modality");
        bool known = false;
        for (std::size_t v = 1; v < scene.volumes.size(); ++v) known |= scene.volumes[v].name == l.modality;
        for (const auto& p : scene.planes) known |= p.name == l.modality;
        if (!known) o.fail("modality", "the name of a plane or (non-reference) volume of this scene");
        l.phase = o.number("phase", 0.0);
        if (!(l.phase >= 0.0 && l.phase < 1.0)) o.fail("phase", "expected a phase in [0,1)");
        if (!o.has("reference")) o.fail("reference", "missing: the point on the reference, [x, y, z] mm");
        if (!o.has("moving")) o.fail("moving", "missing: the point on the modality, [x, y, z] mm");
        l.reference = o.vec3("reference", dvec3(0.0));
        l.moving = o.vec3("moving", dvec3(0.0));
        l.target = o.boolean("target", false);
        o.rejectUnknownKeys();
        scene.landmarks.push_back(l);
    }
}

}  // namespace phasecast::io
