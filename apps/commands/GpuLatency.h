// `phasecast receive --gpu-latency`: the benchmark of a live 2D or 3D stream's way to the GPU.
// Each loop takes the newest image that arrived (older ones are dropped and counted, as a
// display does), uploads it into a ring of three textures (render/LiveTextureRing.h) and polls
// which upload has completed. For each frame that became the one to draw it records the time
// from its receipt (decoded here) to then, and from its message timestamp when the sender
// stamped it with this machine's steady clock (`phasecast replay --synthetic`).
#pragma once

#include "io/igtl/IgtlReceiver.h"

#include <memory>
#include <string>

namespace phasecast::app {

class GpuLatency {
public:
    GpuLatency();  // makes a headless GL context current on this thread
    ~GpuLatency();
    // Takes the newest image of `display` (waiting at most `wait`), uploads it, polls the ring.
    void step(io::LiveMessageRing& display, std::chrono::milliseconds wait);
    // "GPU: 1200 frames resident, receipt -> resident p50 0.8 ms p99 2.1 ms max 3.0 ms; ..."
    std::string summary() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace phasecast::app
