// A movie export of a scene: one or more heart cycles at a frame rate and size, rendered
// offscreen by the layout renderer, one frame per step() so that the viewer can draw a progress bar
// (and cancel) between frames; `phasecast render --movie` runs the same steps in a loop.
#pragma once

#include "annotations/AnnotatedView.h"
#include "fusion/Scene.h"
#include "io/video/MovieWriter.h"
#include "render/GpuScene.h"
#include "render/LayoutRenderer.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace phasecast::app {

struct MovieRequest {
    std::filesystem::path file;  // .mp4 or .avi
    double cycles = 1.0;
    // Frames timed by the phase clock at this rate (frame i at phase i x bpm / (60 x fps)). 0:
    // one frame per acquired phase of the reference sequence, each at that phase exactly, played
    // at the heart rate (phases x bpm / 60 fps): every phase, ED and ES among them, is in it
    // (issue 22). A reference of one frame falls back to DefaultFps.
    double fps = 0.0;
    static constexpr double DefaultFps = 25.0;
    ivec2 size{512, 512};
    io::Overwrite overwrite = io::Overwrite::No;
    bool forcePngSequence = false;
    bool annotations = true;  // burnt into every frame (--no-annotations turns them off)
};

class MovieExport {
public:
    // Copies the scene (display settings are frozen for the export); opens the writer, so a
    // refused target throws io::OutputError here, before any frame is rendered.
    MovieExport(const fusion::Scene& scene, const MovieRequest& request);

    // Renders and writes the next frame; false once every frame is written.
    // Each frame is the scene's workspace layout (one 3D view unless the scene sets another).
    bool step(render::LayoutRenderer& renderer, render::GpuScene& gpu);
    bool done() const { return next_ >= total_; }
    double progress() const { return double(next_) / double(total_); }
    std::size_t frameCount() const { return total_; }
    // The movie's frame rate: the request's, or the acquired phases' at the heart rate.
    double fps() const { return fps_; }
    // One frame per acquired phase (MovieRequest::fps 0 on a multi-frame reference).
    bool perAcquiredPhase() const { return !phases_.empty(); }
    // Moves the finished movie into place; returns where it went.
    std::filesystem::path finish() { return writer_->finish(); }
    bool isPngSequence() const { return writer_->isPngSequence(); }
    // Dropping an unfinished export removes what it wrote (cancel).

private:
    fusion::Scene scene_;
    MovieRequest request_;
    std::unique_ptr<io::MovieWriter> writer_;
    std::unique_ptr<annotations::AnnotatedView> view_;  // made on the first frame, in the GL context
    std::size_t total_ = 1;
    std::size_t next_ = 0;
    double fps_ = MovieRequest::DefaultFps;
    std::vector<double> phases_;  // per acquired phase: the reference's frame phases, in play order
    double phaseOf(std::size_t frame) const;
};

}  // namespace phasecast::app
