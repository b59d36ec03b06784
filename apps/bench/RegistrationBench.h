// phasecast-gpu regmetric MR US: the GPU registration metric (render/RegistrationMetricPass) on a
// real MR-US pair (RESECT case 24 in gpu-run.sh's `regmetric` step), timed as issue 20 states its
// targets: the 3D pair registered from the tracked pose (wall seconds, default real-ultrasound
// options, every MIND evaluation on the GPU), 2D planes resliced from the ultrasound registered
// from a warm start (wall milliseconds each), and the metric's evaluation alone per level, with
// the CPU reference's value at the same pose beside the GPU's. The level timings come first and
// build the MR's smoothed levels (CPU) and their textures, so the registrations after them are
// timed as a second key's would be. Needs a current GL context.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

namespace phasecast::bench {

struct RegistrationBenchOptions {
    int evaluations = 50;  // timed metric evaluations per level
    int planes = 10;       // resliced planes registered from a warm start
    bool volume = true;    // also register the 3D pair (minutes on a software renderer)
    double warmMm = 1.0, warmDegrees = 1.0;  // the warm start's offset from the plane's true pose
};

// Prints a table as it goes; returns the figures as JSON.
nlohmann::ordered_json runRegistrationBench(const std::filesystem::path& mrFile, const std::filesystem::path& usFile,
                                            const RegistrationBenchOptions& options);

}  // namespace phasecast::bench
