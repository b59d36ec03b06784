// Reading scene files: first the whole JSON is checked and turned into a scene without data
// (so that a typo in the last modality fails before any volume is loaded), then every source
// is read, in order, with progress.
#include "io/scene/SceneFile.h"
#include "io/scene/SceneEnums.h"
#include "io/scene/SceneLandmarks.h"
#include "io/scene/SceneMeasurements.h"
#include "io/scene/ScenePlaneCalibration.h"
#include "fusion/PlanePlacement.h"

#include "fusion/DefaultScene.h"
#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/scene/ItkTransformFile.h"
#include "io/JsonFields.h"
#include "io/scene/SceneQualityFields.h"
#include "io/scene/TransferFunctionFile.h"
#include "io/MatrixText.h"
#include "io/scene/SceneWorkspace.h"
#include "io/SourceSize.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "io/VolumeReader.h"
#include "io/UserCalibration.h"
#include "io/igtl/IgtlAddress.h"
#include "io/output/InputRegistry.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace phasecast::io {

namespace fs = std::filesystem;
using namespace fusion;

fs::path resolveScenePath(const fs::path& sceneFile, const std::string& written) {
    const fs::path p(written);
    if (p.is_absolute()) return p.lexically_normal();
    return (fs::absolute(sceneFile).parent_path() / p).lexically_normal();
}

namespace {

// What the second pass must do for one layer once its source is read.
struct PendingLoad {
    bool isVolume = true;
    std::size_t layer = 0;
    std::string pointer;  // "/modalities/3"
    std::vector<double> framePhases;
    std::optional<std::string> preset;  // transfer function from a preset over the data's range
    std::optional<std::pair<double, double>> presetRange;
    bool unitDistanceGiven = false;
    std::vector<std::pair<std::string, std::string>> registrationFiles;  // (pointer, resolved path)
    std::optional<EchoView> echoView;  // planes: "echoView", how to lay out a plane its file does not place
    bool live = false;  // planes: an igtl:// source, whose frames and poses arrive while viewing
};

// A source named in the file, resolved and checked before anything is loaded.
std::string existingSource(JsonObject& o, const std::string& key) {
    const std::string written = o.requireString(key);
    if (written.empty()) o.fail(key, "expected a file name, found \"\"");
    const fs::path resolved = resolveScenePath(o.file(), written);
    std::error_code ec;
    if (!fs::exists(resolved, ec))
        o.fail(key, "no such file: " + resolved.string() + " (\"" + written +
                        "\" resolved relative to the scene file's folder)");
    return resolved.string();
}

std::vector<double> framePhasesOf(JsonObject& o) {
    std::vector<double> phases = o.numbers("framePhases");
    for (std::size_t i = 0; i < phases.size(); ++i) {
        const std::string p = childPointer(o.pointer("framePhases"), i);
        if (!(phases[i] >= 0.0 && phases[i] < 1.0)) failAt(o.file(), p, "expected a phase in [0,1)");
        if (i > 0 && !(phases[i] > phases[i - 1])) failAt(o.file(), p, "expected phases in ascending order");
    }
    return phases;
}

// "registration": {"matrix": M} | {"phases": [...], "matrices": [M, ...]} | {"file": F} |
// {"phases": [...], "files": [F, ...]}; matrices are referenceFromModality.
void readRegistration(JsonObject& layer, Registration& reg, PendingLoad& pending) {
    std::optional<JsonObject> o = layer.optionalObject("registration");
    if (!o) return;
    const Json* matrix = o->find("matrix");
    const Json* matrices = o->find("matrices");
    const Json* file = o->find("file");
    const Json* files = o->find("files");
    const int given = int(matrix != nullptr) + int(matrices != nullptr) + int(file != nullptr) + int(files != nullptr);
    if (given != 1) o->fail("", "expected exactly one of \"matrix\", \"matrices\", \"file\", \"files\"");
    const std::vector<double> phases = o->numbers("phases");
    for (std::size_t i = 0; i < phases.size(); ++i) {
        const std::string p = childPointer(o->pointer("phases"), i);
        if (!(phases[i] >= 0.0 && phases[i] < 1.0)) failAt(o->file(), p, "expected a phase in [0,1)");
        if (i > 0 && !(phases[i] > phases[i - 1])) failAt(o->file(), p, "expected phases in ascending order");
    }
    reg.phases = phases;
    const auto checkCount = [&](std::size_t n, const std::string& key) {
        if (n == 0) o->fail(key, "expected at least one transform");
        if (n != phases.size())
            o->fail("phases", "expected one phase per entry of \"" + key + "\" (" + std::to_string(n) + "), found " +
                                  std::to_string(phases.size()));
    };
    if (matrix) {
        if (phases.size() > 1) o->fail("phases", "expected at most one phase with \"matrix\"; use \"matrices\"");
        reg.referenceFromModality = {jsonMatrix(*matrix, o->file(), o->pointer("matrix"))};
    } else if (matrices) {
        jsonArray(*matrices, o->file(), o->pointer("matrices"));
        checkCount(matrices->size(), "matrices");
        for (std::size_t i = 0; i < matrices->size(); ++i)
            reg.referenceFromModality.push_back(jsonMatrix((*matrices)[i], o->file(), childPointer(o->pointer("matrices"), i)));
    } else if (file) {
        if (phases.size() > 1) o->fail("phases", "expected at most one phase with \"file\"; use \"files\"");
        pending.registrationFiles.emplace_back(o->pointer("file"), existingSource(*o, "file"));
    } else {
        jsonArray(*files, o->file(), o->pointer("files"));
        checkCount(files->size(), "files");
        for (std::size_t i = 0; i < files->size(); ++i) {
            const std::string p = childPointer(o->pointer("files"), i);
            if (!(*files)[i].is_string()) failAt(o->file(), p, "expected a file name");
            const fs::path resolved = resolveScenePath(o->file(), (*files)[i].get<std::string>());
            std::error_code ec;
            if (!fs::exists(resolved, ec))
                failAt(o->file(), p, "no such file: " + resolved.string() + " (resolved relative to the scene file's folder)");
            pending.registrationFiles.emplace_back(p, resolved.string());
        }
    }
    o->rejectUnknownKeys();
}

TransferFunction readTransferFunction(JsonObject& layer, PendingLoad& pending, bool reference) {
    TransferFunction tf;
    std::optional<JsonObject> o = layer.optionalObject("transferFunction");
    if (!o) {
        pending.preset = reference ? "cardiac-mr" : "ultrasound";
        return tf;
    }
    const Json* points = o->find("points");
    const Json* preset = o->find("preset");
    if ((points != nullptr) == (preset != nullptr)) o->fail("", "expected exactly one of \"points\" and \"preset\"");
    if (o->has("unitDistanceMm")) {
        tf.unitDistanceMm = o->numberIn("unitDistanceMm", 1.0, 0.0, 1e6, true);
        pending.unitDistanceGiven = true;
    }
    if (preset) {
        pending.preset = o->choice("preset", "", TransferFunction::presetNames());
        const std::vector<double> range = o->numbers("range");
        if (!range.empty()) {
            if (range.size() != 2 || !(range[0] < range[1])) o->fail("range", "expected [lo, hi] with lo < hi");
            pending.presetRange = std::make_pair(range[0], range[1]);
        }
    } else {
        tf.points = readControlPoints(*o, "points");
    }
    o->rejectUnknownKeys();
    return tf;
}

struct Parsed {
    Scene scene;
    std::vector<PendingLoad> loads;  // one per layer, in file order
    bool hasCamera = false;          // without one the scene opens fitted to its layers
    bool hasHeartRate = false;       // playback "bpm": without it, the reference's own cycle
};

void readVolume(JsonObject& o, Parsed& out) {
    VolumeLayer layer;
    PendingLoad pending;
    pending.isVolume = true;
    pending.layer = out.scene.volumes.size();
    pending.pointer = o.pointer();
    layer.source = existingSource(o, "source");
    layer.name = o.string("name", fs::path(layer.source).filename().string());
    layer.opacity = o.numberIn("opacity", layer.opacity, 0.0, 1.0);
    layer.visible = o.boolean("visible", layer.visible);
    layer.interpolateTime = o.boolean("interpolateTime", layer.interpolateTime);
    pending.framePhases = framePhasesOf(o);
    layer.transferFunction = readTransferFunction(o, pending, out.scene.volumes.empty());
    readRegistration(o, layer.registration, pending);
    readShading(o, layer.shading);
    readLayerClipping(o, layer.clipping);
    o.rejectUnknownKeys();
    out.scene.volumes.push_back(std::move(layer));
    out.loads.push_back(std::move(pending));
}

void readPlane(JsonObject& o, Parsed& out) {
    PlaneLayer layer;
    PendingLoad pending;
    pending.isVolume = false;
    pending.layer = out.scene.planes.size();
    pending.pointer = o.pointer();
    if (const Json* src = o.find("source"); src && src->is_string() && isIgtlSource(src->get<std::string>())) {
        // A live plane: its frames and their poses (the IMAGE matrices) come over the network.
        parseIgtlAddress(src->get<std::string>(), o.file(), o.pointer("source"));
        layer.source = src->get<std::string>();
        pending.live = true;
        for (const char* key : {"pose", "poses", "tracking", "framePhases", "echoView", "mmPerPixel", "rPeakFrames"})
            if (o.has(key)) o.fail(key, "a live (igtl://) plane is posed and timed by its messages: remove \"" + std::string(key) + "\"");
    } else {
        layer.source = existingSource(o, "source");
    }
    layer.name = o.string("name", pending.live ? "live " + parseIgtlAddress(layer.source, o.file(), o.pointer("source")).device
                                               : fs::path(layer.source).filename().string());
    const Json* pose = o.find("pose");
    const Json* poses = o.find("poses");
    if (pose && poses) o.fail("poses", "expected \"pose\" or \"poses\", not both");
    if (pose) layer.worldFromImage = {jsonMatrix(*pose, o.file(), o.pointer("pose"))};
    if (poses && poses->is_string()) {
        if (poses->get<std::string>() != "tracked")
            o.fail("poses", "expected \"tracked\" or an array of 4x4 matrices, found " + poses->dump());
        layer.tracking.enabled = true;
    } else if (poses) {
        jsonArray(*poses, o.file(), o.pointer("poses"));
        for (std::size_t i = 0; i < poses->size(); ++i)
            layer.worldFromImage.push_back(jsonMatrix((*poses)[i], o.file(), childPointer(o.pointer("poses"), i)));
    }
    if (std::optional<JsonObject> t = o.optionalObject("tracking")) {
        if (!layer.tracking.enabled) t->fail("", "tracking settings need \"poses\": \"tracked\"");
        if (t->has("calibration")) layer.tracking.calibration = existingSource(*t, "calibration");
        layer.tracking.world = t->string("world", layer.tracking.world);
        if (layer.tracking.world.empty()) t->fail("world", "expected a coordinate frame name such as \"Reference\"");
        t->rejectUnknownKeys();
    }
    layer.window = o.numberIn("window", layer.window, 0.0, 1e12);
    layer.level = o.number("level", layer.level);
    layer.colorMap = readColourMap(o, "colorMap", ColorMap::Gray);
    if (std::optional<JsonObject> fan = o.optionalObject("fan")) {
        layer.sector = SectorMode::Fan;
        if (fan->has("apexPixel")) {
            const std::vector<double> apex = fan->numbers("apexPixel");
            if (apex.size() != 2) fan->fail("apexPixel", "expected [column, row] of the fan's apex in pixels");
            layer.fan.apexPixel = {apex[0], apex[1]};
        }
        layer.fan.halfAngleDegrees = fan->numberIn("halfAngleDegrees", layer.fan.halfAngleDegrees, 0.0, 90.0, true);
        layer.fan.nearMm = fan->numberIn("nearMm", layer.fan.nearMm, 0.0, 1e6);
        layer.fan.farMm = fan->numberIn("farMm", layer.fan.farMm, 0.0, 1e9, true);
        layer.fan.tiltDegrees = fan->numberIn("tiltDegrees", layer.fan.tiltDegrees, -180.0, 180.0);
        if (!(layer.fan.farMm > layer.fan.nearMm)) fan->fail("farMm", "expected farMm > nearMm");
        fan->rejectUnknownKeys();
        if (o.has("sector") && o.choice("sector", "fan", {"fan"}) != "fan") o.fail("sector", "expected \"fan\" with a fan");
    } else {
        layer.sector = readEnum(o, "sector", SectorMode::NonZero, {SectorMode::NonZero, SectorMode::All, SectorMode::Fan});
        if (layer.sector == SectorMode::Fan)
            o.fail("fan", "\"sector\": \"fan\" needs a \"fan\" object (apexPixel, halfAngleDegrees, nearMm, farMm)");
    }
    layer.opacity = o.numberIn("opacity", layer.opacity, 0.0, 1.0);
    layer.visible = o.boolean("visible", layer.visible);
    layer.interpolateTime = o.boolean("interpolateTime", layer.interpolateTime);
    pending.framePhases = framePhasesOf(o);
    readRegistration(o, layer.registration, pending);
    readLayerClipping(o, layer.clipping);
    readPlaneCalibration(o, layer.calibration);
    pending.echoView = readEchoView(o);
    if (pending.echoView && (!layer.worldFromImage.empty() || layer.tracking.enabled)) o.fail("echoView", "a plane with a \"pose\" or \"poses\" is placed by them");
    // PLUS keeps the pixel size in the transforms (ImageToProbe; an exported sequence's
    // ImageToReference): a second scale would shrink the plane by it.
    if (layer.tracking.enabled && layer.calibration.mmPerPixel > 0.0)
        o.fail("mmPerPixel", "a tracked plane's pixel size is in its PLUS transforms (ImageToProbe, ImageToReference); "
                             "remove \"mmPerPixel\"");
    o.rejectUnknownKeys();
    out.scene.planes.push_back(std::move(layer));
    out.loads.push_back(std::move(pending));
}

void readView(JsonObject& root, Scene& scene) {
    if (std::optional<JsonObject> c = root.optionalObject("camera")) {
        scene.camera.eye = c->vec3("eye", scene.camera.eye);
        scene.camera.target = c->vec3("target", scene.camera.target);
        scene.camera.up = c->vec3("up", scene.camera.up);
        scene.camera.fovYDegrees = c->numberIn("fovYDegrees", scene.camera.fovYDegrees, 0.0, 179.0, true);
        if (glm::length(scene.camera.eye - scene.camera.target) == 0.0) c->fail("target", "expected a target apart from the eye");
        if (glm::length(scene.camera.up) == 0.0) c->fail("up", "expected a non-zero up direction");
        c->rejectUnknownKeys();
    }
    scene.clipPlanes = readClipPlanes(root, "clipPlanes");
    scene.cropBox = readCropBox(root, "cropBox", scene.cropBox);
    if (std::optional<JsonObject> r = root.optionalObject("render")) {
        RenderSettings& s = scene.render;
        s.stepScale = r->numberIn("stepScale", s.stepScale, 0.0, 100.0, true);
        s.terminationOpacity = r->numberIn("terminationOpacity", s.terminationOpacity, 0.0, 1.0, true);
        s.jitter = r->boolean("jitter", s.jitter);
        s.jitterSeed = std::uint32_t(r->integer("jitterSeed", s.jitterSeed, 0, 0xffffffffLL));
        s.background = r->vec3("background", s.background);
        for (int c = 0; c < 3; ++c)
            if (!(s.background[c] >= 0.0 && s.background[c] <= 1.0))
                failAt(r->file(), childPointer(r->pointer("background"), std::size_t(c)), "expected a number in [0,1]");
        s.overlap = readEnum(*r, "overlap", OverlapMode::Composite, {OverlapMode::Composite, OverlapMode::MaxOpacity});
        s.mode = readEnum(*r, "mode", RenderMode::Composite,
                          {RenderMode::Composite, RenderMode::MaximumIntensity, RenderMode::MinimumIntensity});
        r->rejectUnknownKeys();
    }
    if (std::optional<JsonObject> p = root.optionalObject("playback")) {
        Playback& s = scene.playback;
        s.bpm = p->numberIn("bpm", s.bpm, 0.0, 400.0, true);
        s.rPeaks = p->numbers("rPeaks");
        if (s.rPeaks.size() == 1) p->fail("rPeaks", "expected at least two R peaks (seconds), or none");
        for (std::size_t i = 1; i < s.rPeaks.size(); ++i)
            if (!(s.rPeaks[i] > s.rPeaks[i - 1]))
                failAt(p->file(), childPointer(p->pointer("rPeaks"), i), "expected R-peak times in ascending order");
        s.speed = p->numberIn("speed", s.speed, 0.0, 100.0);
        s.loop = p->boolean("loop", s.loop);
        s.playing = p->boolean("playing", s.playing);
        s.phase = p->number("phase", s.phase);
        if (!(s.phase >= 0.0 && s.phase < 1.0)) p->fail("phase", "expected a phase in [0,1)");
        for (auto [key, field] : {std::pair{"endDiastolePhase", &Playback::endDiastolePhase},
                                  std::pair{"endSystolePhase", &Playback::endSystolePhase}}) {
            if (!p->has(key)) continue;
            const double phi = p->number(key, 0.0);
            if (!(phi >= 0.0 && phi < 1.0)) p->fail(key, "expected a cardiac phase in [0,1)");
            s.*field = phi;
        }
        p->rejectUnknownKeys();
    }
}

Parsed parseScene(const Json& json, const fs::path& file) {
    Parsed out;
    JsonObject root(json, file, "");
    const std::string format = root.string("format", SceneFormatName);
    if (format != SceneFormatName) root.fail("format", std::string("expected \"") + SceneFormatName + "\", found \"" + format + "\"");
    const Json& version = root.require("version");
    if (!version.is_number_integer() || version.get<long long>() < 1)
        root.fail("version", "expected the scene format version, an integer (this build reads 1 to " +
                                 std::to_string(Scene::Version) + ")");
    if (version.get<long long>() > Scene::Version)
        root.fail("version", "the scene was written by a newer phasecast (format version " + version.dump() +
                                 "); this build reads up to " + std::to_string(Scene::Version));
    const Json& modalities = jsonArray(root.require("modalities"), file, "/modalities");
    if (modalities.empty()) root.fail("modalities", "expected at least one modality");
    for (std::size_t i = 0; i < modalities.size(); ++i) {
        JsonObject m(modalities[i], file, childPointer("/modalities", i));
        const std::string kind = m.choice("kind", "", {"volume", "plane"});
        if (kind.empty()) m.fail("kind", "missing: expected \"volume\" or \"plane\"");
        if (kind == "volume") readVolume(m, out);
        else readPlane(m, out);
    }
    out.hasCamera = root.has("camera");
    const Json* playback = root.find("playback");
    out.hasHeartRate = playback && playback->is_object() && playback->contains("bpm");
    readView(root, out.scene);
    readWorkspace(root, out.scene);
    readSceneLandmarks(root, out.scene);
    readSceneMeasurements(root, out.scene);
    root.rejectUnknownKeys();
    return out;
}

Registration registrationFromFiles(const PendingLoad& pending, const Registration& parsed, const fs::path& sceneFile) {
    Registration reg;
    reg.phases = parsed.phases;
    for (const auto& [pointer, path] : pending.registrationFiles) {
        registerInput(path);
        // An ITK file maps fixed (reference) points to moving (modality) points; the scene wants
        // referenceFromModality = fixedFromMoving. A plain matrix file is referenceFromModality.
        if (isItkTransformFile(path))
            reg.referenceFromModality.push_back(readItkTransform(path).fixedFromMoving());
        else
            reg.referenceFromModality.push_back(readMatrixFile(path));
    }
    try {
        reg.validate();
    } catch (const std::invalid_argument& e) {
        throw InputError(sceneFile, pending.pointer + "/registration", e.what());
    }
    return reg;
}

void applyFramePhases(VolumeSequence& seq, const PendingLoad& pending, const fs::path& sceneFile) {
    if (pending.framePhases.empty()) return;
    if (pending.framePhases.size() != seq.frameCount())
        throw InputError(sceneFile, pending.pointer + "/framePhases",
                         "expected one phase per frame of the source (" + std::to_string(seq.frameCount()) + "), found " +
                             std::to_string(pending.framePhases.size()));
    if (seq.framePhases != pending.framePhases) {  // the file's cycle is not what these phases are fractions of
        seq.cycleMs = 0.0;
        seq.cycleAssumed = false;
    }
    seq.framePhases = pending.framePhases;
    seq.phaseSource = PhaseSource::Scene;
}

void loadVolume(VolumeLayer& layer, const PendingLoad& pending, const fs::path& sceneFile, const Progress& progress) {
    VolumeSequence seq = readVolumeSequence(layer.source, progress);
    applyFramePhases(seq, pending, sceneFile);
    if (pending.preset) {
        const auto [lo, hi] = pending.presetRange ? *pending.presetRange : presetWindow(*pending.preset, seq);
        const double unit = layer.transferFunction.unitDistanceMm;
        layer.transferFunction = TransferFunction::preset(*pending.preset, lo, hi);
        const dvec3 sp = seq.geometry.spacing;
        // As sceneForVolume: opacity per finest voxel spacing unless the file says otherwise.
        layer.transferFunction.unitDistanceMm = pending.unitDistanceGiven ? unit : std::min({sp.x, sp.y, sp.z});
    }
    layer.sequence = std::make_shared<const VolumeSequence>(std::move(seq));
}

void loadPlane(PlaneLayer& layer, const PendingLoad& pending, const fs::path& sceneFile, const Progress& progress) {
    VolumeSequence images;
    if (layer.tracking.enabled) {
        TrackedSequenceOptions options;
        options.calibration = layer.tracking.calibration;
        TrackedSequence tracked = readTrackedSequence(layer.source, options, progress);
        // Frames whose chain is broken keep the pose of the nearest frame that has one.
        std::vector<std::optional<dmat4>> poses;
        for (std::size_t k = 0; k < tracked.frames.size(); ++k) poses.push_back(tracked.worldFromImage(k, layer.tracking.world));
        for (std::size_t k = 0; k < poses.size(); ++k) {
            std::optional<dmat4> pose;
            for (std::size_t d = 0; d < poses.size() && !pose; ++d) {
                if (k >= d && poses[k - d]) pose = poses[k - d];
                else if (k + d < poses.size() && poses[k + d]) pose = poses[k + d];
            }
            if (!pose)
                throw InputError(sceneFile, pending.pointer + "/poses",
                                 "no transform chain from Image to " + layer.tracking.world + " in " + layer.source +
                                     (layer.tracking.calibration.empty() ? " (give \"tracking\": {\"calibration\": ...})" : ""));
            layer.worldFromImage.push_back(*pose);
        }
        images = std::move(tracked.images);
    } else {
        images = readVolumeSequence(layer.source, progress);
    }
    if (!images.isPlanar())
        throw InputError(sceneFile, pending.pointer + "/source",
                         "expected a 2D image sequence for a plane, " + layer.source + " has " +
                             std::to_string(images.geometry.dims.z) + " slices");
    if (layer.worldFromImage.size() > 1 && layer.worldFromImage.size() != images.frameCount())
        throw InputError(sceneFile, pending.pointer + "/poses",
                         "expected one pose for all frames or one per frame (" + std::to_string(images.frameCount()) +
                             "), found " + std::to_string(layer.worldFromImage.size()));
    applyFramePhases(images, pending, sceneFile);
    layer.images = std::make_shared<const VolumeSequence>(std::move(images));
}

// The decoded size of every source, from the headers alone, against the host memory budget.
void checkSourcesFitMemory(const Parsed& parsed, const fs::path& file) {
    std::uint64_t total = 0;
    for (const PendingLoad& pending : parsed.loads) {
        if (pending.live) continue;  // frames come one at a time, bounded by the receiver
        const std::string& source =
            pending.isVolume ? parsed.scene.volumes[pending.layer].source : parsed.scene.planes[pending.layer].source;
        if (const auto size = decodedBytesOf(source)) total += size->bytes;
    }
    checkMemoryBudget(total, file, "/modalities", "the sources decode to");
}

}  // namespace

Scene readScene(const fs::path& file, const Progress& progress, const LayerCountCheck& checkLayerCounts) {
    requireRegularFile(file);
    registerInput(file);
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().size() > (64u << 20)) throw InputError(file, "", "too large for a scene file (over 64 MiB)");
    Parsed parsed = parseScene(parseJsonText(text.str(), file), file);
    // The caller's limits, before any source is read (forty 3D volumes would otherwise be
    // loaded, gigabytes and many seconds, only to be refused).
    if (checkLayerCounts) {
        try {
            checkLayerCounts(parsed.scene.volumes.size(), parsed.scene.planes.size());
        } catch (const std::invalid_argument& e) {
            throw InputError(file, "/modalities", e.what());
        }
    }
    checkSourcesFitMemory(parsed, file);

    const std::size_t n = parsed.loads.size();
    for (std::size_t i = 0; i < n; ++i) {
        const PendingLoad& pending = parsed.loads[i];
        const Progress sub = [&](double f, std::string_view what) {
            if (progress) progress((double(i) + std::clamp(f, 0.0, 1.0)) / double(n), what);
        };
        if (pending.isVolume) {
            VolumeLayer& layer = parsed.scene.volumes[pending.layer];
            if (progress) progress(double(i) / double(n), "loading " + layer.name);
            loadVolume(layer, pending, file, sub);
            if (!pending.registrationFiles.empty())
                layer.registration = registrationFromFiles(pending, layer.registration, file);
        } else {
            PlaneLayer& layer = parsed.scene.planes[pending.layer];
            if (pending.live) continue;  // no images until the viewer's receiver brings them
            if (progress) progress(double(i) / double(n), "loading " + layer.name);
            loadPlane(layer, pending, file, sub);
            if (!pending.registrationFiles.empty())
                layer.registration = registrationFromFiles(pending, layer.registration, file);
        }
    }
    // The user's scale and R peaks, once the reference (whose end-diastole R lands on) is read.
    const double rPhase = rPeakTargetPhase(parsed.scene);
    for (const PendingLoad& pending : parsed.loads) {
        if (pending.isVolume || pending.live) continue;  // pending.layer indexes the volumes then
        PlaneLayer& layer = parsed.scene.planes[pending.layer];
        // A plane without a scale gets the assumed cardiac depth (io/UserCalibration.h).
        if (!layer.calibration.any() && !lacksPixelScale(layer)) continue;
        try {
            applyPlaneCalibration(layer, rPhase);
        } catch (const std::invalid_argument& e) {
            const bool timing = !layer.calibration.rPeakFrames.empty();
            throw InputError(file, pending.pointer + (timing ? "/rPeakFrames" : "/mmPerPixel"), e.what());
        }
    }
    // A plane its file does not place (an echo DICOM, a video) lands on the cursor in its echo
    // view (fusion/PlanePlacement.h), not at the world origin; a pose, given or tracked, wins.
    for (const PendingLoad& pending : parsed.loads)
        if (!pending.isVolume && needsPlacement(parsed.scene.planes[pending.layer]))
            placePlaneAtCursor(parsed.scene, pending.layer, pending.echoView.value_or(EchoView::Acquired));
    if (!parsed.hasCamera) parsed.scene.camera = layoutCamera(parsed.scene, parsed.scene.workspace.layout);
    if (!parsed.hasHeartRate) parsed.scene.playback.bpm = defaultHeartRate(parsed.scene);
    if (progress) progress(1.0, "scene loaded");
    return std::move(parsed.scene);
}

}  // namespace phasecast::io
