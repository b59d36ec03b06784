#include "SceneLoading.h"

#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"
#include "io/InputError.h"
#include "io/VolumeReader.h"

#include <algorithm>

namespace phasecast::app {

namespace {
bool isSceneFile(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".json";
}
}  // namespace

fusion::Scene loadScene(const std::filesystem::path& file, const io::Progress& progress) {
    if (isSceneFile(file)) throw io::InputError(file, "", "scene files are not supported by this build yet");
    auto seq = std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(file, progress));
    return fusion::sceneForVolume(seq, file.stem().string(), file.string());
}

fusion::Scene demoScene(const DemoOptions& options, const io::Progress& progress) {
    fusion::PhantomOptions po;
    po.size = options.size;
    po.phases = options.phases;
    auto seq = std::make_shared<fusion::VolumeSequence>(fusion::makeHeartPhantom(po, [&](int done, int total) {
        if (progress) progress(double(done) / total, "building the phantom");
    }));
    fusion::Scene scene = fusion::sceneForVolume(seq, "MR phantom", "built-in phantom");
    scene.camera.zoom(1.6);
    return scene;
}

}  // namespace phasecast::app
