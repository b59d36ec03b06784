// Writing scene files: every setting inline (registrations, poses, transfer-function points),
// sources relative to the scene file's folder, numbers with enough digits to read back exactly.
#include "io/scene/SceneFile.h"
#include "io/scene/SceneEnums.h"
#include "io/scene/SceneLandmarks.h"
#include "io/scene/SceneMeasurements.h"
#include "io/scene/ScenePlaneCalibration.h"

#include "io/InputError.h"
#include "io/JsonFields.h"
#include "io/scene/SceneWorkspace.h"
#include "io/scene/SceneQualityFields.h"

#include <fstream>

namespace phasecast::io {

namespace fs = std::filesystem;
using namespace fusion;

namespace {

// The source as the scene file will name it: relative to the scene's folder where possible.
std::string relativeSource(const std::string& source, const fs::path& sceneFile) {
    if (source.rfind("igtl://", 0) == 0) return source;  // a live stream's address, not a file
    const fs::path abs = fs::absolute(fs::path(source)).lexically_normal();
    const fs::path dir = fs::absolute(sceneFile).parent_path().lexically_normal();
    const fs::path rel = abs.lexically_relative(dir);
    return rel.empty() ? abs.generic_string() : rel.generic_string();
}

OrderedJson registrationJson(const Registration& reg) {
    OrderedJson o = OrderedJson::object();
    if (reg.referenceFromModality.size() == 1 && reg.phases.empty()) {
        o["matrix"] = matrixToJson(reg.referenceFromModality[0]);
        return o;
    }
    o["phases"] = reg.phases;
    OrderedJson matrices = OrderedJson::array();
    for (const dmat4& m : reg.referenceFromModality) matrices.push_back(matrixToJson(m));
    o["matrices"] = matrices;
    return o;
}

void commonFields(OrderedJson& o, const std::string& name, const std::string& source, const std::string& pointer,
                  const VolumeSequence* data, double opacity, bool visible, bool interpolateTime,
                  const Registration& registration, const fs::path& sceneFile) {
    if (source.empty())
        throw InputError(sceneFile, pointer + "/source",
                         "the layer \"" + name + "\" has no source file; write its data to a file first");
    o["name"] = name;
    o["source"] = relativeSource(source, sceneFile);
    o["opacity"] = opacity;
    o["visible"] = visible;
    o["interpolateTime"] = interpolateTime;
    if (data && data->phaseSource == PhaseSource::Scene) o["framePhases"] = data->framePhases;
    if (!registration.isIdentity()) o["registration"] = registrationJson(registration);
}

}  // namespace

std::string sceneToJsonText(const Scene& scene, const fs::path& file) {
    OrderedJson root = OrderedJson::object();
    root["format"] = SceneFormatName;
    root["version"] = Scene::Version;
    OrderedJson modalities = OrderedJson::array();
    for (const VolumeLayer& v : scene.volumes) {
        OrderedJson o = OrderedJson::object();
        o["kind"] = "volume";
        commonFields(o, v.name, v.source, "/modalities/" + std::to_string(modalities.size()), v.sequence.get(), v.opacity,
                     v.visible, v.interpolateTime, v.registration, file);
        OrderedJson points = OrderedJson::array();
        for (const ControlPoint& p : v.transferFunction.points)
            points.push_back({{"value", p.value}, {"rgba", {p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a}}});
        o["transferFunction"] = {{"points", points}, {"unitDistanceMm", v.transferFunction.unitDistanceMm}};
        writeShading(o, v.shading);
        writeLayerClipping(o, v.clipping);
        modalities.push_back(o);
    }
    for (const PlaneLayer& p : scene.planes) {
        OrderedJson o = OrderedJson::object();
        o["kind"] = "plane";
        commonFields(o, p.name, p.source, "/modalities/" + std::to_string(modalities.size()), p.images.get(), p.opacity,
                     p.visible, p.interpolateTime, p.registration, file);
        const bool live = p.source.rfind("igtl://", 0) == 0;  // posed by its messages: no pose saved
        if (live) {
        } else if (p.tracking.enabled) {
            o["poses"] = "tracked";
            OrderedJson t = {{"world", p.tracking.world}};
            if (!p.tracking.calibration.empty()) t["calibration"] = relativeSource(p.tracking.calibration, file);
            o["tracking"] = t;
        } else if (p.worldFromImage.size() == 1) {
            o["pose"] = matrixToJson(p.worldFromImage[0]);
        } else if (!p.worldFromImage.empty()) {
            OrderedJson poses = OrderedJson::array();
            for (const dmat4& m : p.worldFromImage) poses.push_back(matrixToJson(m));
            o["poses"] = poses;
        }
        o["window"] = p.window;
        o["level"] = p.level;
        o["colorMap"] = p.colorMap;
        o["sector"] = p.sector;
        if (p.sector == SectorMode::Fan)
            o["fan"] = {{"apexPixel", {p.fan.apexPixel.x, p.fan.apexPixel.y}}, {"halfAngleDegrees", p.fan.halfAngleDegrees},
                        {"nearMm", p.fan.nearMm}, {"farMm", p.fan.farMm}, {"tiltDegrees", p.fan.tiltDegrees}};
        writeLayerClipping(o, p.clipping);
        writePlaneCalibration(o, p.calibration);
        modalities.push_back(o);
    }
    root["modalities"] = modalities;
    const Camera& c = scene.camera;
    root["camera"] = {{"eye", toJson(c.eye)}, {"target", toJson(c.target)}, {"up", toJson(c.up)}, {"fovYDegrees", c.fovYDegrees}};
    root["clipPlanes"] = clipPlanesJson(scene.clipPlanes);
    root["cropBox"] = cropBoxJson(scene.cropBox);
    const RenderSettings& r = scene.render;
    root["render"] = {{"stepScale", r.stepScale},
                      {"terminationOpacity", r.terminationOpacity},
                      {"jitter", r.jitter},
                      {"jitterSeed", r.jitterSeed},
                      {"background", toJson(r.background)},
                      {"overlap", r.overlap},
                      {"mode", r.mode}};
    const Playback& pb = scene.playback;
    root["playback"] = {{"bpm", pb.bpm},   {"rPeaks", pb.rPeaks},   {"speed", pb.speed},
                        {"loop", pb.loop}, {"playing", pb.playing}, {"phase", pb.phase}};
    if (pb.endDiastolePhase) root["playback"]["endDiastolePhase"] = *pb.endDiastolePhase;
    if (pb.endSystolePhase) root["playback"]["endSystolePhase"] = *pb.endSystolePhase;
    writeWorkspace(scene, root);
    if (!scene.landmarks.empty()) root["landmarks"] = landmarksToJson(scene.landmarks);
    if (!scene.measurements.empty()) root["measurements"] = measurementsToJson(scene.measurements);
    return prettyJson(root);
}

void writeScene(const Scene& scene, const fs::path& file, Overwrite overwrite) {
    const std::string text = sceneToJsonText(scene, file);
    writeOutputFile(file, overwrite, text);
}

}  // namespace phasecast::io
