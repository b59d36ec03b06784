#include "SceneLoading.h"

#include "Log.h"

#include "fusion/DefaultScene.h"
#include "io/InputError.h"
#include "io/scene/PhantomScene.h"
#include "io/scene/SceneFile.h"
#include "io/UserCalibration.h"
#include "io/VolumeReader.h"
#include "io/dicom/FanSearchBox.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "io/output/InputRegistry.h"
#include "render/SceneLimits.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace phasecast::app {

namespace {
bool isSceneFile(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".json";
}

// The demo's files are made once per user and size, then reused.
std::filesystem::path demoCacheDir(const DemoOptions& o) {
    std::filesystem::path base;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) base = xdg;
    else if (const char* home = std::getenv("HOME"); home && *home) base = std::filesystem::path(home) / ".cache";
    else base = std::filesystem::temp_directory_path();
    return base / "phasecast" / ("demo-v2-" + std::to_string(o.size) + "-" + std::to_string(o.phases));
}
}  // namespace

// What the renderer can draw, checked where the file is known so that the message names it.
void checkRenderable(const fusion::Scene& scene, const std::filesystem::path& file) {
    try {
        render::checkLayerCounts(scene.volumes.size(), scene.planes.size());
    } catch (const std::invalid_argument& e) {
        throw io::InputError(file, "modalities", e.what());
    }
    for (const auto& v : scene.volumes)
        if (v.sequence && v.sequence->components != 1)
            throw io::InputError(v.source.empty() ? file : std::filesystem::path(v.source), "components",
                                 "a volume modality needs one scalar per voxel; colour volumes are not supported");
}

fusion::Scene readSceneFile(const std::filesystem::path& scene, const io::Progress& progress) {
    return io::readScene(scene, progress, render::checkLayerCounts);
}

namespace {

// DICOM Ultrasound Image and Ultrasound Multi-frame Image storage (and their retired forms).
bool isUltrasoundImage(const fusion::VolumeSequence& seq) {
    const std::string& uid = seq.readReport.sopClassUid;
    return uid.rfind("1.2.840.10008.5.1.4.1.1.3", 0) == 0 || uid.rfind("1.2.840.10008.5.1.4.1.1.6", 0) == 0;
}

// The frames of a PLUS sequence with their poses where the file chains Image to Reference (an
// exported sequence's ImageToReference; a raw one needs the PLUS calibration, which only a
// scene file can name), the frames without a chain taking the nearest frame's pose. None when
// no frame has a chain: the plane is then shown in its own image frame.
std::vector<dmat4> trackedPoses(const fusion::TrackedSequence& tracked) {
    std::vector<std::optional<dmat4>> poses;
    for (std::size_t k = 0; k < tracked.frames.size(); ++k) poses.push_back(tracked.worldFromImage(k, "Reference"));
    std::vector<dmat4> out;
    for (std::size_t k = 0; k < poses.size(); ++k)
        for (std::size_t d = 0; d < poses.size(); ++d) {
            if (k >= d && poses[k - d]) { out.push_back(*poses[k - d]); break; }
            if (k + d < poses.size() && poses[k + d]) { out.push_back(*poses[k + d]); break; }
        }
    return out.size() == poses.size() ? out : std::vector<dmat4>{};
}

}  // namespace

fusion::Scene planeOnlyScene(const std::filesystem::path& file, std::shared_ptr<const fusion::VolumeSequence> images,
                             const io::Progress& progress) {
    fusion::Scene scene;
    fusion::PlaneLayer p;
    p.name = file.stem().stem().string();
    p.source = std::filesystem::absolute(file).lexically_normal().string();
    const bool tracked = io::isTrackedSequenceName(file);
    if (tracked) {
        fusion::TrackedSequence sequence = io::readTrackedSequence(file, {}, progress);
        io::checkTrackedFields(file, sequence.images.frameCount());  // refused as `info` refuses it
        p.worldFromImage = trackedPoses(sequence);
        p.tracking.enabled = !p.worldFromImage.empty();  // saved as "poses": "tracked", read back alike
        if (!p.tracking.enabled)
            log::warn("phasecast: {}: no transform chain from Image to Reference (a raw PLUS sequence needs its "
                      "calibration ImageToProbe: give it in a scene file, docs/SCENE_FORMAT.md); the frames are "
                      "shown in their own image frame", file.string());
        p.images = std::make_shared<const fusion::VolumeSequence>(std::move(sequence.images));
    } else {
        p.images = std::move(images);
        io::applyPlaneCalibration(p);  // the assumed cardiac depth where the file has no scale
        io::detectPlaneFan(p);
    }
    p.opacity = 1.0;  // alone, the plane is the picture
    scene.planes.push_back(std::move(p));
    scene.camera = fusion::defaultCamera(scene);
    scene.playback.bpm = fusion::defaultHeartRate(scene);
    // A sweep is a path through space, not a heart cycle: it waits on its first frame for the
    // user to step (`step`, `frame K`, the playback slider).
    if (tracked) scene.playback.playing = false;
    checkRenderable(scene, file);
    return scene;
}

fusion::Scene loadScene(const std::filesystem::path& file, const io::Progress& progress) {
    fusion::Scene scene;
    if (isSceneFile(file)) {
        scene = readSceneFile(file, progress);
    } else {
        // An echo or a tracked sweep is a plane, never a one-slice volume played as a beat.
        if (io::isTrackedSequenceName(file)) return planeOnlyScene(file, nullptr, progress);
        auto seq = std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(file, progress));
        if (seq->isPlanar() && (seq->components != 1 || isUltrasoundImage(*seq))) return planeOnlyScene(file, std::move(seq), progress);
        return sceneOfSequence(std::move(seq), file);
    }
    checkRenderable(scene, file);
    return scene;
}

void warnPlanesWithoutScale(const fusion::Scene& scene) {
    for (const std::string& warning : io::pixelScaleWarnings(scene)) log::warn("phasecast: {}", warning);
}

fusion::Scene sceneOfSequence(std::shared_ptr<const fusion::VolumeSequence> seq, const std::filesystem::path& file) {
    if (seq->isPlanar() && seq->components != 1)
        throw io::InputError(file, "", "a 2D colour sequence is a plane modality: open it alone (view/render FILE) or from a scene file (docs/SCENE_FORMAT.md)");
    fusion::Scene scene = fusion::sceneForVolume(std::move(seq), file.stem().string(), file.string());
    checkRenderable(scene, file);
    return scene;
}

std::filesystem::path demoScenePath(const DemoOptions& options, const io::Progress& progress) {
    const std::filesystem::path dir = demoCacheDir(options);
    const std::filesystem::path scene = dir / "scene.json";
    std::error_code ec;
    if (!std::filesystem::exists(scene, ec)) {
        io::PhantomSceneOptions o;
        o.mr.size = options.size;
        o.mr.phases = options.phases;
        io::writePhantomScene(dir, o, progress);
    }
    return scene;
}

fusion::Scene demoScene(const DemoOptions& options, const io::Progress& progress) {
    try {
        return readSceneFile(demoScenePath(options, progress), progress);
    } catch (const io::InputError&) {
        // A cache left half-made by an older build or a crash: make it again. The files it read
        // are the cache's own, made again now: no longer inputs to protect.
        io::forgetInputs();
        std::filesystem::remove_all(demoCacheDir(options));
        return readSceneFile(demoScenePath(options, progress), progress);
    }
}

}  // namespace phasecast::app
