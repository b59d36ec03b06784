// Frame-time measurement of the ray caster on one scene and view, in three modes:
//   static    one phase, the same textures every frame;
//   beating   the phase changes every frame, by rebinding resident textures only;
//   reupload  one texture per volume layer, its contents replaced from host memory every
//             frame (what a renderer without resident phases does);
//   static-shaded, beating-shaded   as static and beating with gradient shading on for every
//             volume (`bench --shading`): the report gives shaded / unshaded.
// GPU time from timer queries around upload + draw, wall time around each frame up to its
// glFinish (so FPS is per serialized frame, a latency figure). For `reupload` the wall time is
// the figure: the timer query misses the driver's host-side copy out of client memory.
// Links render + fusion only, so the lean GPU binary can carry it to a machine without our
// libraries.
#pragma once

#include "fusion/Scene.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace phasecast::bench {

struct BenchOptions {
    ivec2 size{1920, 1080};
    int frames = 200;  // measured frames per mode
    int warmup = 20;
    std::vector<std::string> modes = {"static", "beating", "reupload"};
    void addShadedModes() { modes.insert(modes.end(), {"static-shaded", "beating-shaded"}); }
};

struct ModeResult {
    std::string mode;
    double medianGpuMs = 0, medianWallMs = 0, p90WallMs = 0, fps = 0;
    int frames = 0;
};

struct BenchReport {
    std::string renderer, version, context;
    ivec2 size{0, 0};
    std::size_t gpuBytes = 0;
    double stepMm = 0;
    double samplesPerFrame = 0;  // volume samples actually taken (estimated from the ray lengths)
    std::vector<ModeResult> modes;
    // GPU time of a mode over another's; 0 when either is missing.
    double gpuRatio(const std::string& mode, const std::string& over) const;
    nlohmann::json toJson() const;
    std::string table() const;
};

// Needs a current GL 4.5 context. `label` names the scene in the report.
BenchReport runBenchmark(const fusion::Scene& scene, const BenchOptions& options);

}  // namespace phasecast::bench
