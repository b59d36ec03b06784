// Reads a scene on a worker thread so that the window keeps drawing (and shows progress)
// while files are read; the GPU upload then happens on the GL thread. A failed read keeps
// its message for the window to show instead of dying.
#pragma once

#include "fusion/Scene.h"
#include "io/Progress.h"

#include <atomic>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace phasecast::app {

using SceneSource = std::function<fusion::Scene(const io::Progress&)>;

class SceneLoader {
public:
    SceneLoader(SceneSource source, std::filesystem::path path);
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

private:
    std::filesystem::path path_;
    mutable std::mutex mutex_;
    double fraction_ = 0.0;
    std::string label_ = "reading";
    std::optional<fusion::Scene> scene_;
    std::string error_;
    std::atomic<bool> finished_{false};
    std::thread worker_;
};

}  // namespace phasecast::app
