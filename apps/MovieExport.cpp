#include "MovieExport.h"

#include "fusion/SceneFrame.h"
#include "io/InputError.h"

#include <algorithm>
#include <cmath>

namespace phasecast::app {

namespace {
// The movie's frame rate when each frame is an acquired phase: the phases of one cycle per
// heart cycle (30 phases at 60 bpm: 30 fps), within what the writers take.
double perPhaseFps(std::size_t phases, const fusion::Playback& playback) {
    return std::clamp(double(phases) * playback.bpm * std::abs(playback.speed) / 60.0, 1.0, 240.0);
}
}  // namespace

MovieExport::MovieExport(const fusion::Scene& scene, const MovieRequest& request) : scene_(scene), request_(request) {
    if (!(request.cycles > 0.0 && request.cycles <= 1000.0))
        throw io::InputError(request.file, "cycles", "expected a number of heart cycles in (0, 1000]");
    const fusion::VolumeSequence* reference = scene_.referenceSequence();
    if (request.fps <= 0.0 && reference && reference->frameCount() > 1) {
        phases_ = reference->framePhases;
        std::sort(phases_.begin(), phases_.end());
        if (scene_.playback.speed < 0) std::reverse(phases_.begin(), phases_.end());
        fps_ = perPhaseFps(phases_.size(), scene_.playback);
        total_ = std::max<std::size_t>(1, std::size_t(std::llround(request.cycles * double(phases_.size()))));
    } else {
        fps_ = request.fps > 0.0 ? request.fps : MovieRequest::DefaultFps;
        total_ = io::movieFrameCount(request.cycles, fps_, scene_.playback.bpm, scene_.playback.speed);
    }
    io::MovieOptions o;
    o.fps = fps_;
    o.size = request.size;
    o.overwrite = request.overwrite;
    o.forcePngSequence = request.forcePngSequence;
    writer_ = std::make_unique<io::MovieWriter>(request.file, o);
}

double MovieExport::phaseOf(std::size_t frame) const {
    if (!phases_.empty()) return phases_[frame % phases_.size()];
    return io::movieFramePhase(frame, fps_, scene_.playback.bpm, scene_.playback.speed);
}

bool MovieExport::step(render::LayoutRenderer& renderer, render::GpuScene& gpu) {
    if (done()) return false;
    const double phase = phaseOf(next_);
    const double seconds = double(next_) / fps_;  // wall time of the frame (flicker)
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
