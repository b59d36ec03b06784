#include "bench/FetchCeiling.h"

#include "render/Bindings.h"
#include "render/gl/Framebuffer.h"
#include "render/gl/Program.h"
#include "render/gl/Query.h"
#include "render/gl/Texture.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace phasecast::bench {

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

bool FetchCeiling::timedOnGpu() const { return medianGpuMs > 0.05 * medianWallMs; }

double FetchCeiling::samplesPerSecond() const {
    const double samples = double(size.x) * size.y * samplesPerInvocation;
    const double ms = timedOnGpu() ? medianGpuMs : medianWallMs;
    return ms > 0.0 ? samples / (ms * 1e-3) : 0.0;
}

FetchCeiling measureFetchCeiling(ivec2 size, int frames, int samplesPerInvocation) {
    FetchCeiling c;
    c.size = size;
    c.samplesPerInvocation = samplesPerInvocation;
    c.frames = frames;
    const int n = c.volume;
    // Seeded noise: no texel pattern that a cache or a compressor could favour.
    std::vector<std::uint16_t> texels(std::size_t(n) * n * n);
    std::mt19937 random(1);
    for (auto& t : texels) t = std::uint16_t(random() >> 16);
    render::gl::Texture volume = render::gl::Texture::create3D(GL_R16, n, n, n);
    volume.upload3D(GL_RED, GL_UNSIGNED_SHORT, texels.data());
    volume.setLinearClamp();

    const render::gl::Program program =
        render::gl::Program::buildCompute("bench/ceiling.comp", {"SAMPLES " + std::to_string(samplesPerInvocation)});
    render::gl::Framebuffer target(size.x, size.y);
    program.set("uSize", glm::vec2(size));
    // Half a texel per step along an oblique direction, like the march's half-voxel step.
    const glm::vec3 dir = glm::normalize(glm::vec3(0.3f, 0.2f, 1.0f));
    program.set("uStep", dir * (0.5f / float(n)));
    volume.bind(PC_UNIT_VOLUME_A);
    target.bindAsImage(PC_IMAGE_OUTPUT);

    // One dispatch at a time, finished before the next, as the benchmark's frames.
    std::vector<render::gl::TimerQuery> queries;
    for (int i = 0; i < frames; ++i) queries.push_back(render::gl::TimerQuery::create());
    std::vector<double> wallMs;
    for (int i = -3; i < frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        if (i >= 0) queries[std::size_t(i)].begin();
        program.dispatchCovering(size);
        if (i >= 0) render::gl::TimerQuery::end();
        glFinish();
        const auto elapsed = std::chrono::steady_clock::now() - start;
        if (i >= 0) wallMs.push_back(std::chrono::duration<double, std::milli>(elapsed).count());
    }
    std::vector<double> gpuMs;
    for (const auto& q : queries) gpuMs.push_back(q.milliseconds());
    c.medianGpuMs = median(gpuMs);
    c.medianWallMs = median(wallMs);
    return c;
}

}  // namespace phasecast::bench
