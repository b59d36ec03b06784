#include "viewer/SceneLoader.h"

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

std::optional<fusion::Scene> SceneLoader::takeScene() {
    if (!finished_) return std::nullopt;
    if (worker_.joinable()) worker_.join();
    std::lock_guard lock(mutex_);
    std::optional<fusion::Scene> out = std::move(scene_);
    scene_.reset();
    return out;
}

}  // namespace phasecast::app
