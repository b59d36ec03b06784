// Small volumes of known content for GL tests: the phantom sampled on any grid (oblique,
// anisotropic, non-cubic), and markers placed at known world points.
#pragma once

#include "fusion/Phantom.h"
#include "fusion/VolumeSequence.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

namespace phasecast::test {

// Fills a uint16 sequence on `geometry` with f(world point, phase) in [0,1] scaled to 40000.
inline std::shared_ptr<fusion::VolumeSequence> sampleOnGrid(const fusion::VolumeGeometry& geometry, int frames,
                                                            const std::function<double(const dvec3&, double)>& f) {
    auto seq = std::make_shared<fusion::VolumeSequence>();
    seq->geometry = geometry;
    seq->scalarType = fusion::ScalarType::UInt16;
    const dmat4 worldFromIndex = geometry.worldFromIndex();
    const ivec3 d = geometry.dims;
    for (int k = 0; k < frames; ++k) {
        auto data = std::make_shared<std::vector<std::byte>>(geometry.voxelCount() * 2);
        auto* out = reinterpret_cast<std::uint16_t*>(data->data());
        const double phi = double(k) / frames;
        for (int z = 0; z < d.z; ++z)
            for (int y = 0; y < d.y; ++y)
                for (int x = 0; x < d.x; ++x) {
                    const double v = f(transformPoint(worldFromIndex, dvec3(x, y, z)), phi);
                    out[(std::size_t(z) * d.y + y) * d.x + x] = std::uint16_t(std::lround(std::clamp(v, 0.0, 1.0) * 40000.0));
                }
        seq->frames.push_back(std::move(data));
    }
    seq->setEvenPhases();
    return seq;
}

// A solid ball of radius r (mm) about `centre`, its edge a linear ramp `edgeMm` wide: smooth
// enough for central-difference normals. Values 1 inside, 0 outside.
inline std::function<double(const dvec3&, double)> ball(const dvec3& centre, double r, double edgeMm = 4.0) {
    return [=](const dvec3& p, double) { return std::clamp((r - glm::length(p - centre)) / edgeMm + 0.5, 0.0, 1.0); };
}

inline fusion::VolumeGeometry obliqueGeometry() {
    fusion::VolumeGeometry g;
    g.dims = {40, 56, 24};
    g.spacing = {3.1, 2.3, 5.7};
    const dmat4 r = glm::rotate(dmat4(1.0), glm::radians(28.0), glm::normalize(dvec3(0.3, 1.0, 0.5)));
    g.direction = dmat3(r);
    // Centre the grid on the phantom's heart.
    const dvec3 halfExtent = g.direction * (dvec3(g.dims - 1) * g.spacing * 0.5);
    g.origin = dvec3(2.0, -3.0, 1.0) - halfExtent;
    return g;
}

}  // namespace phasecast::test

namespace phasecast::test {

// A 2D+t "ultrasound" plane centred at `centre`, spanning `sizeMm` along unit axes u and v:
// a fan (apex at the top edge's middle, +-35 degrees) of a ring pattern that changes per frame;
// zero outside the fan. Gray (1 component) or colour (3 components, Doppler-like red/blue).
inline std::shared_ptr<fusion::VolumeSequence> makePlane(const dvec3& centre, const dvec3& u, const dvec3& v,
                                                         double sizeMm, int pixels, int frames, bool colour = false) {
    auto seq = std::make_shared<fusion::VolumeSequence>();
    fusion::VolumeGeometry& g = seq->geometry;
    g.dims = {pixels, pixels, 1};
    const double px = sizeMm / pixels;
    g.spacing = {px, px, 1.0};
    g.direction = dmat3(glm::normalize(u), glm::normalize(v), glm::normalize(glm::cross(u, v)));
    g.origin = centre - (g.direction[0] + g.direction[1]) * (0.5 * sizeMm - 0.5 * px);
    seq->scalarType = fusion::ScalarType::UInt8;
    seq->components = colour ? 3 : 1;
    for (int k = 0; k < frames; ++k) {
        auto data = std::make_shared<std::vector<std::byte>>(std::size_t(pixels) * pixels * seq->components);
        for (int y = 0; y < pixels; ++y)
            for (int x = 0; x < pixels; ++x) {
                const double dx = x - pixels * 0.5, dy = y + 0.5;
                const double r = std::sqrt(dx * dx + dy * dy), angle = std::atan2(dx, dy);
                const bool inFan = std::abs(angle) < glm::radians(35.0) && r < pixels * 0.95;
                const double ring = 0.5 + 0.5 * std::cos(r * 0.35 - k * 0.9);
                const std::size_t i = (std::size_t(y) * pixels + x) * seq->components;
                if (!colour) {
                    (*data)[i] = std::byte(inFan ? std::uint8_t(20 + 235 * ring) : 0);
                } else {
                    (*data)[i + 0] = std::byte(inFan ? std::uint8_t(40 + 215 * ring) : 0);
                    (*data)[i + 1] = std::byte(inFan ? std::uint8_t(30) : 0);
                    (*data)[i + 2] = std::byte(inFan ? std::uint8_t(40 + 215 * (1 - ring)) : 0);
                }
            }
        seq->frames.push_back(std::move(data));
    }
    seq->setEvenPhases();
    return seq;
}

}  // namespace phasecast::test
