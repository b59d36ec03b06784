#include "SceneLoading.h"

#include "bindings.glsl"

#include "fusion/DefaultScene.h"
#include "io/InputError.h"
#include "io/scene/PhantomScene.h"
#include "io/scene/SceneFile.h"
#include "io/UserCalibration.h"
#include "io/VolumeReader.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "io/output/InputRegistry.h"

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
    if (scene.volumes.size() > PC_MAX_VOLUMES)
        throw io::InputError(file, "modalities", "at most " + std::to_string(PC_MAX_VOLUMES) + " volume modalities, found " +
                                                     std::to_string(scene.volumes.size()));
    if (scene.planes.size() > PC_MAX_PLANES)
        throw io::InputError(file, "modalities", "at most " + std::to_string(PC_MAX_PLANES) + " plane modalities, found " +
                                                     std::to_string(scene.planes.size()));
    for (const auto& v : scene.volumes)
        if (v.sequence && v.sequence->components != 1)
            throw io::InputError(v.source.empty() ? file : std::filesystem::path(v.source), "components",
                                 "a volume modality needs one scalar per voxel; colour volumes are not supported");
}

fusion::Scene loadScene(const std::filesystem::path& file, const io::Progress& progress) {
    fusion::Scene scene;
    if (isSceneFile(file)) {
        scene = io::readScene(file, progress);
    } else {
        auto sequence = std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(file, progress));
        if (io::isTrackedSequenceName(file)) io::checkTrackedFields(file, sequence->frameCount());  // as `info` does
        return sceneOfSequence(sequence, file);
    }
    checkRenderable(scene, file);
    return scene;
}

void warnPlanesWithoutScale(const fusion::Scene& scene) {
    for (const std::string& warning : io::pixelScaleWarnings(scene)) std::fprintf(stderr, "phasecast: %s\n", warning.c_str());
}

fusion::Scene sceneOfSequence(std::shared_ptr<const fusion::VolumeSequence> seq, const std::filesystem::path& file) {
    if (seq->isPlanar() && seq->components != 1)
        throw io::InputError(file, "", "a 2D colour sequence is a plane modality: open it from a scene file (docs/SCENE_FORMAT.md)");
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
        return io::readScene(demoScenePath(options, progress), progress);
    } catch (const io::InputError&) {
        // A cache left half-made by an older build or a crash: make it again. The files it read
        // are the cache's own, made again now: no longer inputs to protect.
        io::forgetInputs();
        std::filesystem::remove_all(demoCacheDir(options));
        return io::readScene(demoScenePath(options, progress), progress);
    }
}

}  // namespace phasecast::app
