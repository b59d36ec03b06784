// A single volume file opened progressively (issue 10): a worker thread reads it frame by frame
// (io::readVolumeFrameByFrame) while the caller draws. The scene exists as soon as the header is
// read and frame 0 is in; the other frames join its sequence on the caller's thread (deliver())
// as they arrive, and GpuScene::sync() uploads each one as it joins, so that phase 0 is drawn
// while the rest still inflates. `render` and the viewer open a lone .nii/.nii.gz this way.
//
// Threads: the worker only ever touches the hand-over queue (under its mutex); the sequence is
// written by the caller's thread alone, so whatever reads it there (the GPU scene, the first
// scene's transfer function from frame 0) needs no lock.
#pragma once

#include "fusion/Scene.h"
#include "io/Progress.h"

#include <cstddef>
#include <exception>
#include <filesystem>
#include <memory>
#include <thread>

namespace phasecast::app {

// A lone NIfTI file (not a scene file): read frame by frame where its frames are stored one after
// the other.
bool opensProgressively(const std::filesystem::path& file);

class ProgressiveLoad {
public:
    // Starts the worker. `progress` is called on the worker thread.
    explicit ProgressiveLoad(std::filesystem::path file, io::Progress progress = {});
    ~ProgressiveLoad();  // stops the worker at its next frame and joins it
    ProgressiveLoad(const ProgressiveLoad&) = delete;
    ProgressiveLoad& operator=(const ProgressiveLoad&) = delete;

    // Waits for the header and frame 0, then the scene loadScene() makes of the file, whose
    // sequence holds the frames that have arrived and empty entries for the others. Rethrows
    // the reader's error (io::InputError: exit 3).
    fusion::Scene firstScene();
    // Moves the frames that arrived since into the sequence; returns how many. Rethrows a
    // failure of the read once the frames before it are in, the frames it did not give marked
    // missing in the sequence first (VolumeSequence::missingFrames).
    std::size_t deliver();
    // deliver() until frame k (every frame) has joined.
    void waitForFrame(std::size_t k);
    void waitForAll();
    bool complete() const;
    std::size_t joined() const { return joined_; }
    std::size_t total() const;
    // Drops the sequence's host copy of frame k once the GPU has it and nothing on the host
    // reads it any more (`render`: no picking, no registration). Frame 0 may go too once what is
    // fitted to it is taken: the scene's transfer function and camera (firstScene) and the slice
    // views' automatic window and bounds (fusion::automaticWindow, fusion::signalBounds, kept per
    // sequence).
    void releaseHostFrame(std::size_t k);
    std::size_t hostFramesReleased() const { return released_; }

private:
    void markMissingFrames(const std::exception_ptr& failure);
    struct Shared;
    std::shared_ptr<Shared> shared_;
    std::shared_ptr<fusion::VolumeSequence> sequence_;
    std::filesystem::path file_;
    std::size_t joined_ = 0, released_ = 0;
    std::thread worker_;
};

}  // namespace phasecast::app
