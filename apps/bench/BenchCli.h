// The command-line options that the benchmark binaries share (phasecast-gpu bench and
// phasecast-vtk-peer bench): the phantom, the picture size, the step and the frame counts, so
// that one set of arguments gives both binaries the same data and view.
#pragma once

#include "fusion/Math.h"
#include "fusion/Scene.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace phasecast::bench {

struct PhantomBenchArgs {
    std::string size = "1920x1080";
    int volume = 256;
    int phases = 20;
    int frames = 200;
    double stepScale = 0.5;
    // The camera moved this many times closer than the default whole-volume view: at 3 the
    // phantom heart fills most of the picture's height, as a user zoomed in on it sees it.
    double zoom = 1.0;
    std::string json;
    std::vector<std::string> modes;  // empty: every mode of the binary
};

void addPhantomBenchOptions(CLI::App& command, PhantomBenchArgs& args);
// Applies the arguments that set the view and the march (--step, --zoom) to a scene.
void applyViewArgs(const PhantomBenchArgs& args, fusion::Scene& scene);
// "WxH" to pixels; throws CLI::ValidationError naming --size.
ivec2 parseSize(const std::string& text);

}  // namespace phasecast::bench
