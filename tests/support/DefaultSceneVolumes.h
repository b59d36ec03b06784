// Small volumes and checks for the tests of what phasecast shows by default
// (fusion/DefaultScene.h): float32 sequences of any content on any grid, single images (one
// slice over time), a camera's screen axes, and percentiles indexed as the default windows
// index them.
#pragma once

#include "fusion/Camera.h"
#include "fusion/VolumeSequence.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

namespace phasecast::test {

// The camera's screen axes in the world: into the screen, right, up.
struct ScreenAxes {
    dvec3 forward, right, up;
};
inline ScreenAxes screenAxes(const fusion::Camera& c) {
    const fusion::RayBasis b = c.rayBasis(1.0);
    return {glm::normalize(b.forward), glm::normalize(b.rightStep), glm::normalize(b.upStep)};
}

inline dmat3 obliqueDirection(double degrees, const dvec3& axis) {
    return dmat3(glm::rotate(dmat4(1.0), glm::radians(degrees), glm::normalize(axis)));
}

// A float32 sequence on `g`, every voxel of every frame f(index).
template <typename F>
std::shared_ptr<fusion::VolumeSequence> floatVolume(const fusion::VolumeGeometry& g, F f, int frames = 1) {
    auto seq = std::make_shared<fusion::VolumeSequence>();
    seq->geometry = g;
    seq->scalarType = fusion::ScalarType::Float32;
    for (int k = 0; k < frames; ++k) {
        auto data = std::make_shared<std::vector<std::byte>>(g.voxelCount() * 4);
        std::size_t i = 0;
        for (int z = 0; z < g.dims.z; ++z)
            for (int y = 0; y < g.dims.y; ++y)
                for (int x = 0; x < g.dims.x; ++x, ++i) {
                    const float v = float(f(ivec3(x, y, z)));
                    std::memcpy(data->data() + 4 * i, &v, 4);
                }
        seq->frames.push_back(std::move(data));
    }
    seq->setEvenPhases();
    return seq;
}

// A 2D+t image of 96 x 64 pixels on `direction`, as a cine or a tracked ultrasound frame is read.
inline std::shared_ptr<fusion::VolumeSequence> singleImage(const dmat3& direction, dvec3 spacing, int frames = 3) {
    fusion::VolumeGeometry g;
    g.dims = {96, 64, 1};
    g.spacing = spacing;
    g.direction = direction;
    g.origin = dvec3(-20.0, 35.0, 12.0);
    return floatVolume(g, [](ivec3 i) { return 10.0 + i.x + 2 * i.y; }, frames);
}

// The value at fraction q of the sorted values, as the default windows index it.
inline double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[std::size_t(q * double(v.size() - 1))];
}

}  // namespace phasecast::test
