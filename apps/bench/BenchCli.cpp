#include "bench/BenchCli.h"

#include <cstdio>

namespace phasecast::bench {

void addPhantomBenchOptions(CLI::App& c, PhantomBenchArgs& a) {
    c.add_option("--size", a.size, "picture size WxH")->capture_default_str();
    c.add_option("--volume", a.volume, "phantom voxels per axis")->check(CLI::Range(16, 1024))->capture_default_str();
    c.add_option("--phases", a.phases, "phantom phases")->check(CLI::Range(1, 256))->capture_default_str();
    c.add_option("--frames", a.frames, "measured frames per mode")
        ->check(CLI::Range(10, 100000))
        ->capture_default_str();
    c.add_option("--step", a.stepScale, "ray step as a fraction of the voxel spacing")
        ->check(CLI::Range(0.05, 4.0))
        ->capture_default_str();
    c.add_option("--zoom", a.zoom, "camera this many times closer than the whole-volume view (3: the phantom heart fills the picture)")
        ->check(CLI::Range(0.1, 20.0))
        ->capture_default_str();
    c.add_option("--json", a.json, "write the figures as JSON");
}

void applyViewArgs(const PhantomBenchArgs& a, fusion::Scene& scene) {
    scene.render.stepScale = a.stepScale;
    if (a.zoom != 1.0) scene.camera.zoom(a.zoom);
}

ivec2 parseSize(const std::string& s) {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384)
        throw CLI::ValidationError("--size", "expected WxH, e.g. 1920x1080");
    return {w, h};
}

}  // namespace phasecast::bench
