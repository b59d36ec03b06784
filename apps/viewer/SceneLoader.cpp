#include "viewer/SceneLoader.h"

#include "SceneLoading.h"

#include "io/InputError.h"

namespace phasecast::app {

SceneLoader::SceneLoader(SceneSource source, std::filesystem::path path) : path_(std::move(path)) {
    worker_ = std::thread([this, source = std::move(source)] {
        const io::Progress progress = [this](double f, std::string_view what) {
            std::lock_guard lock(mutex_);
            fraction_ = f;
            label_ = std::string(what);
        };
        try {
            fusion::Scene scene = source(progress);
            std::lock_guard lock(mutex_);
            scene_ = std::move(scene);
        } catch (const std::bad_alloc&) {
            error_ = "out of memory while reading " + path_.string();
        } catch (const std::exception& e) {
            error_ = e.what();
        }
        finished_ = true;
    });
}

SceneLoader::~SceneLoader() {
    if (worker_.joinable()) worker_.join();
}

double SceneLoader::fraction() const {
    std::lock_guard lock(mutex_);
    return fraction_;
}

std::string SceneLoader::label() const {
    std::lock_guard lock(mutex_);
    return label_;
}

std::unique_ptr<SceneLoader> SceneLoader::open(const std::filesystem::path& file, SceneAdjust adjust) {
    if (!opensProgressively(file)) {
        return std::make_unique<SceneLoader>(
            [file, adjust](const io::Progress& p) { return adjust ? adjust(loadScene(file, p)) : loadScene(file, p); }, file);
    }
    // The worker waits for frame 0 only; the load (its own reading thread) outlives it.
    auto arriving = std::make_shared<std::unique_ptr<ProgressiveLoad>>();
    auto loader = std::make_unique<SceneLoader>(
        [arriving, file, adjust](const io::Progress& p) {
            p(0.0, "reading frame 0");
            *arriving = std::make_unique<ProgressiveLoad>(file);
            fusion::Scene scene = (*arriving)->firstScene();
            return adjust ? adjust(std::move(scene)) : scene;
        },
        file);
    loader->arriving_ = std::move(arriving);
    return loader;
}

std::unique_ptr<ProgressiveLoad> SceneLoader::takeArriving() {
    if (!finished_) return nullptr;
    if (worker_.joinable()) worker_.join();
    return arriving_ ? std::move(*arriving_) : nullptr;
}

std::optional<fusion::Scene> SceneLoader::takeScene() {
    if (!finished_) return std::nullopt;
    if (worker_.joinable()) worker_.join();
    std::lock_guard lock(mutex_);
    std::optional<fusion::Scene> out = std::move(scene_);
    scene_.reset();
    return out;
}

}  // namespace phasecast::app
