// `bench --ceiling`: the card's trilinear fetch rate for R16 3D textures, measured with a trivial
// full-screen compute kernel (shaders/bench/ceiling.comp) on a 256^3 texture of seeded noise.
// The march takes one such fetch per volume sample, so samples/s over this rate says how close
// the march runs to what the texture units allow.
#pragma once

#include "fusion/Math.h"

namespace phasecast::bench {

struct FetchCeiling {
    ivec2 size{0, 0};              // invocations, one per pixel
    int volume = 256;              // texels per axis
    int samplesPerInvocation = 0;  // trilinear fetches each invocation takes
    int frames = 0;                // timed dispatches
    double medianGpuMs = 0.0;
    double medianWallMs = 0.0;     // up to each dispatch's glFinish
    // Whether the timer query covered the dispatch. llvmpipe's does not (it times only work it
    // bins for rasterization, and runs a lone dispatch outside that): there the wall time is used.
    bool timedOnGpu() const;
    double samplesPerSecond() const;  // fetches per second at the median dispatch time
};

// Needs a current GL 4.5 context. Times `frames` dispatches after a few untimed ones.
FetchCeiling measureFetchCeiling(ivec2 size, int frames, int samplesPerInvocation = 64);

}  // namespace phasecast::bench
