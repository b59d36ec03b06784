#include "io/scene/SceneMeasurements.h"

#include "io/InputError.h"

#include <stdexcept>

namespace phasecast::io {

namespace {

OrderedJson pointsToJson(const std::vector<dvec3>& points) {
    OrderedJson out = OrderedJson::array();
    for (const dvec3& p : points) out.push_back(toJson(p));
    return out;
}

std::vector<dvec3> readPoints(JsonObject& o, std::size_t wanted) {
    const Json& list = jsonArray(o.require("points"), o.file(), o.pointer("points"));
    if (list.size() != wanted) o.fail("points", std::to_string(wanted) + " points [x, y, z] (mm, LPS)");
    std::vector<dvec3> out;
    for (std::size_t i = 0; i < list.size(); ++i) out.push_back(jsonVec3(list[i], o.file(), childPointer(o.pointer("points"), i)));
    return out;
}

}  // namespace

OrderedJson measurementsToJson(const std::vector<fusion::Measurement>& measurements) {
    OrderedJson out = OrderedJson::array();
    for (const fusion::Measurement& m : measurements) {
        OrderedJson j{{"name", m.name}, {"kind", m.kind == fusion::MeasurementKind::Distance ? "distance" : "angle"}};
        if (!m.perPhase) {
            j["points"] = pointsToJson(m.sets.at(0).points);
        } else {
            j["phases"] = OrderedJson::array();
            for (const fusion::MeasurementPoints& s : m.sets) j["phases"].push_back({{"phase", s.phase}, {"points", pointsToJson(s.points)}});
        }
        out.push_back(j);
    }
    return out;
}

void readSceneMeasurements(JsonObject& root, fusion::Scene& scene) {
    const Json* list = root.find("measurements");
    if (!list) return;
    jsonArray(*list, root.file(), root.pointer("measurements"));
    if (list->size() > fusion::MaxMeasurements)
        root.fail("measurements", "at most " + std::to_string(fusion::MaxMeasurements) + " measurements");
    for (std::size_t i = 0; i < list->size(); ++i) {
        JsonObject o((*list)[i], root.file(), childPointer(root.pointer("measurements"), i));
        fusion::Measurement m;
        m.name = o.requireString("name");
        m.kind = o.choice("kind", "distance", {"distance", "angle"}) == "distance" ? fusion::MeasurementKind::Distance
                                                                                   : fusion::MeasurementKind::Angle;
        const std::size_t wanted = fusion::measurementPointCount(m.kind);
        if (o.has("phases") == o.has("points")) o.fail("points", "either \"points\" (all phases) or \"phases\" (per phase)");
        if (o.has("points")) {
            m.sets.push_back({0.0, readPoints(o, wanted)});
        } else {
            m.perPhase = true;
            const Json& phases = jsonArray(o.require("phases"), o.file(), o.pointer("phases"));
            if (phases.empty() || phases.size() > fusion::MaxMeasurementPhases) o.fail("phases", "1 to 256 phases");
            for (std::size_t k = 0; k < phases.size(); ++k) {
                JsonObject p(phases[k], o.file(), childPointer(o.pointer("phases"), k));
                if (!p.has("phase")) p.fail("phase", "missing: the reference phase in [0,1) the points were placed at");
                const double phase = p.numberIn("phase", 0.0, 0.0, 1.0);
                if (phase >= 1.0) p.fail("phase", "a phase in [0,1)");
                m.sets.push_back({phase, readPoints(p, wanted)});
                p.rejectUnknownKeys();
            }
        }
        o.rejectUnknownKeys();
        try {
            fusion::validateMeasurement(m);
        } catch (const std::invalid_argument& e) {
            throw InputError(root.file(), o.pointer(), e.what());
        }
        scene.measurements.push_back(std::move(m));
    }
}

}  // namespace phasecast::io
