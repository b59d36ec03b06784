#include "MovieExport.h"

#include "fusion/SceneFrame.h"
#include "io/InputError.h"

namespace phasecast::app {

MovieExport::MovieExport(const fusion::Scene& scene, const MovieRequest& request) : scene_(scene), request_(request) {
    io::MovieOptions o;
    o.fps = request.fps;
    o.size = request.size;
    o.overwrite = request.overwrite;
    o.forcePngSequence = request.forcePngSequence;
    if (!(request.cycles > 0.0 && request.cycles <= 1000.0))
        throw io::InputError(request.file, "cycles", "expected a number of heart cycles in (0, 1000]");
    writer_ = std::make_unique<io::MovieWriter>(request.file, o);
    total_ = io::movieFrameCount(request.cycles, request.fps, scene_.playback.bpm, scene_.playback.speed);
}

bool MovieExport::step(render::LayoutRenderer& renderer, render::GpuScene& gpu) {
    if (done()) return false;
    const double phase = io::movieFramePhase(next_, request_.fps, scene_.playback.bpm, scene_.playback.speed);
    const double seconds = double(next_) / request_.fps;  // wall time of the frame (flicker)
    const fusion::SceneFrame frame = fusion::frameAt(scene_, phase);
    // A movie frame shows its own phase: a streamed sequence's frame is waited for.
    gpu.prefetch(scene_, frame, 1);
    gpu.finishStreaming();
    if (!view_) view_ = std::make_unique<annotations::AnnotatedView>(request_.annotations);
    writer_->write(view_->render(renderer, scene_, frame, gpu, request_.size, seconds));
    ++next_;
    return !done();
}

}  // namespace phasecast::app
