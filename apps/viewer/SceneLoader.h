// Reads a scene on a worker thread so that the window keeps drawing (and shows progress)
// while files are read; the GPU upload then happens on the GL thread. A failed read keeps
// its message for the window to show instead of dying. A lone NIfTI file is opened
// progressively (ProgressiveLoad): the scene is ready once frame 0 is in, and the load that
// goes on delivering the other frames is handed to the viewer with it (takeArriving()).
#pragma once

#include "ProgressiveLoad.h"

#include "fusion/Scene.h"
#include "io/Progress.h"

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace phasecast::app {

using SceneSource = std::function<fusion::Scene(const io::Progress&)>;

class SceneLoader {
public:
    SceneLoader(SceneSource source, std::filesystem::path path);
    // Opens `file` as loadScene() does, progressively where it can (opensProgressively);
    // `adjust` (may be empty) is applied to the scene before it is handed over.
    using SceneAdjust = std::function<fusion::Scene(fusion::Scene)>;
    static std::unique_ptr<SceneLoader> open(const std::filesystem::path& file, SceneAdjust adjust = {});
    ~SceneLoader();  // joins the worker
    SceneLoader(const SceneLoader&) = delete;
    SceneLoader& operator=(const SceneLoader&) = delete;

    bool finished() const { return finished_; }
    double fraction() const;
    std::string label() const;
    const std::filesystem::path& path() const { return path_; }
    // Once finished: the scene, or the error message (an io::InputError is exit code 3).
    std::optional<fusion::Scene> takeScene();
    const std::string& error() const { return error_; }
    // Once finished, of a progressive open: the load still delivering frames (else empty).
    std::unique_ptr<ProgressiveLoad> takeArriving();

private:
    std::filesystem::path path_;
    mutable std::mutex mutex_;
    double fraction_ = 0.0;
    std::string label_ = "reading";
    std::optional<fusion::Scene> scene_;
    std::string error_;
    // Of a progressive open: made by the worker, taken once finished_.
    std::shared_ptr<std::unique_ptr<ProgressiveLoad>> arriving_;
    std::atomic<bool> finished_{false};
    std::thread worker_;
};

}  // namespace phasecast::app
