#include "SceneLoading.h"

#include "fusion/DefaultScene.h"
#include "io/InputError.h"
#include "io/PhantomScene.h"
#include "io/SceneFile.h"
#include "io/VolumeReader.h"

#include <algorithm>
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

fusion::Scene loadScene(const std::filesystem::path& file, const io::Progress& progress) {
    if (isSceneFile(file)) return io::readScene(file, progress);
    auto seq = std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(file, progress));
    return fusion::sceneForVolume(seq, file.stem().string(), file.string());
}

std::filesystem::path demoScenePath(const DemoOptions& options, const io::Progress& progress) {
    const std::filesystem::path dir = demoCacheDir(options);
    const std::filesystem::path scene = dir / "scene.json";
    if (!std::filesystem::exists(scene)) {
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
        // A cache left half-made by an older build or a crash: make it again.
        std::filesystem::remove_all(demoCacheDir(options));
        return io::readScene(demoScenePath(options, progress), progress);
    }
}

}  // namespace phasecast::app
