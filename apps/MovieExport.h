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

namespace phasecast::app {

struct MovieRequest {
    std::filesystem::path file;  // .mp4 or .avi
    double cycles = 1.0;
    double fps = 25.0;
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
};

}  // namespace phasecast::app
