// Frame-time measurement of the ray caster on one scene and view, in three modes:
//   static    one phase, the same textures every frame;
//   beating   the phase changes every frame, by rebinding resident textures only;
//   reupload  one texture per volume layer, its contents replaced from host memory every
//             frame, every sample marched (what a renderer without resident phases does: no per-frame
//             bricks to skip with);
//   streamed  beating with a GPU budget of a quarter of the MR sequence: frames stream through
//             a ring of textures ahead of playback (render/FrameRing).
//   streamed-paced  streamed played as the viewer plays: a 60 Hz display, a heart at 72 beats
//             a minute (the phase from the frame's time, every frame held to 1/60 s): its count
//             of frames drawn from a neighbouring phase is what a user would see.
//   beating-paced   beating at that pace: streamed-paced's baseline (a card idle most of each
//             display frame may run at lower clocks, which both then show alike).
//   static-shaded, beating-shaded   as static and beating with gradient shading on for every
//             volume (`bench --shading`): the report gives shaded / unshaded.
// GPU time from timer queries around upload + draw, wall time around each frame up to its
// glFinish (so FPS is per serialized frame, a latency figure). For `reupload` the wall time is
// the figure: the timer query misses the driver's host-side copy out of client memory.
// Optionally first the fetch-rate ceiling (FetchCeiling.h); every mode reports the volume samples
// its pictures take (RayCaster::countSamples) and samples/s at the median GPU time, as a fraction
// of the ceiling. The VTK peer (apps/bench/vtkpeer) fills the same report for its modes.
// Links render + fusion only, so the lean GPU binary can carry it to a machine without our
// libraries.
#pragma once

#include "bench/FetchCeiling.h"
#include "fusion/Scene.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace phasecast::bench {

struct BenchOptions {
    ivec2 size{1920, 1080};
    int frames = 200;  // measured frames per mode
    int warmup = 20;
    std::vector<std::string> modes = {"static", "beating", "reupload", "streamed", "beating-paced", "streamed-paced"};
    bool ceiling = false;  // measure the trilinear fetch ceiling first
    bool pairedSteps = true;  // RayCaster::setPairedSteps (--single-step: off)
    ivec2 tile{0, 0};         // RayCaster::setTile; 0: the default 8 x 8
    void addShadedModes() { modes.insert(modes.end(), {"static-shaded", "beating-shaded"}); }
};

// The modes runBenchmark knows, in their order.
const std::vector<std::string>& benchModes();

struct ModeResult {
    std::string mode;
    double medianGpuMs = 0, medianWallMs = 0, p90WallMs = 0, fps = 0;
    int frames = 0;
    std::size_t substitutedFrames = 0;  // streamed: frames drawn from a neighbouring phase
    // Volume samples per picture, counted by the shader (mean over the phases the mode cycles
    // through); 0 where not counted (the VTK peer).
    double countedSamples = 0;
    // Of those, the ones with non-zero opacity (what lossless skipping must keep), and the brick
    // look-ups of empty-space skipping (its overhead): same means, RayCaster::countMarch.
    double visibleSamples = 0;
    double brickVisits = 0;
    double volumeFetches = 0;  // volumes sampled, summed over the steps (one step may fetch several)
    double samplesPerSecond() const { return medianGpuMs > 0 ? countedSamples / (medianGpuMs * 1e-3) : 0.0; }
};

struct BenchReport {
    std::string renderer, version, context;
    std::string textureAccess;  // "bindless handles" or "texture units" (render/TextureAccess.h); phasecast only
    std::string input;  // what was benched ("phantom 256^3 x 20 phases uint16", a file's name and grid)
    std::string peer;  // what drew the pictures when not phasecast (the VTK peer); empty for ours
    ivec2 size{0, 0};
    std::size_t gpuBytes = 0;  // textures phasecast keeps resident; 0 where not known (the peer)
    double stepMm = 0;
    double samplesPerFrame = 0;  // volume samples actually taken (estimated from the ray lengths)
    std::vector<ModeResult> modes;
    std::optional<FetchCeiling> ceiling;
    // The VTK peer: PSNR (dB, RGB) of its picture against phasecast's of the same frame and view.
    // The same over the foreground (pixels not black in either picture) and that fraction.
    std::optional<double> psnrAgainstPhasecastDb, foregroundPsnrAgainstPhasecastDb;
    double foregroundFraction = 0.0;
    // GPU time of a mode over another's; 0 when either is missing.
    double gpuRatio(const std::string& mode, const std::string& over) const;
    nlohmann::json toJson() const;
    std::string table() const;
};

// Volume samples a picture of the scene's first phase takes without early termination: the sum
// over pixels and volumes of (ray length inside that volume's box) / step, on every 4th pixel.
double estimateVolumeSamples(const fusion::Scene& scene, ivec2 size);

// Needs a current GL 4.5 context. `label` names the scene in the report.
BenchReport runBenchmark(const fusion::Scene& scene, const BenchOptions& options);

}  // namespace phasecast::bench
