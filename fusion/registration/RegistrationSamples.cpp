#include "fusion/registration/RegistrationSamples.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace phasecast::fusion {

MovingGrid movingGrid(const VolumeSequence& images, std::size_t frame, const dmat4& modalityFromIndex,
                      const std::vector<std::uint8_t>& sector, int factor) {
    const VolumeGeometry& g = images.geometry;
    if (factor < 1) throw std::invalid_argument("registration: the coarsening factor must be at least 1");
    if (frame >= images.frameCount()) throw std::invalid_argument("registration: no such moving frame");
    if (!sector.empty() && sector.size() != g.voxelCount())
        throw std::invalid_argument("registration: the sector mask must have one entry per pixel");
    const ivec3 f(factor, factor, g.dims.z > 1 ? factor : 1);
    MovingGrid out;
    out.dims = glm::max(g.dims / f, ivec3(1));
    const std::size_t n = std::size_t(out.dims.x) * out.dims.y * out.dims.z;
    out.points.resize(n);
    out.values.assign(n, 0.0);
    out.mask.assign(n, 0);
    // From the placement, not the geometry: a tracked frame's calibration carries its scale.
    const auto step = [&](int axis) { return glm::length(dvec3(modalityFromIndex[axis])) * f[axis]; };
    out.spacingMm = std::min({step(0), step(1), g.dims.z > 1 ? step(2) : INFINITY});
    for (int z = 0; z < out.dims.z; ++z)
        for (int y = 0; y < out.dims.y; ++y)
            for (int x = 0; x < out.dims.x; ++x) {
                const std::size_t k = (std::size_t(z) * out.dims.y + y) * out.dims.x + x;
                double sum = 0.0;
                int inside = 0, total = 0;
                for (int dz = 0; dz < f.z; ++dz)
                    for (int dy = 0; dy < f.y; ++dy)
                        for (int dx = 0; dx < f.x; ++dx) {
                            const ivec3 p(x * f.x + dx, y * f.y + dy, z * f.z + dz);
                            if (p.x >= g.dims.x || p.y >= g.dims.y || p.z >= g.dims.z) continue;
                            const std::size_t v = (std::size_t(p.z) * g.dims.y + p.y) * g.dims.x + p.x;
                            ++total;
                            if (!sector.empty() && sector[v] == 0) continue;
                            ++inside;
                            sum += images.value(frame, v);
                        }
                // A block that straddles the fan's edge would average in the black outside.
                out.mask[k] = inside == total && total > 0 ? 1 : 0;
                out.values[k] = inside > 0 ? sum / inside : 0.0;
                const dvec3 centre = dvec3(x * f.x, y * f.y, z * f.z) + 0.5 * dvec3(f - 1);
                out.points[k] = transformPoint(modalityFromIndex, centre);
            }
    return out;
}

VolumeSequence gradientMagnitude(const VolumeSequence& volume, std::size_t frame) {
    const VolumeGeometry& g = volume.geometry;
    VolumeSequence out;
    out.geometry = g;
    out.scalarType = ScalarType::Float32;
    out.components = 1;
    auto data = std::make_shared<std::vector<std::byte>>(g.voxelCount() * sizeof(float));
    auto* grad = reinterpret_cast<float*>(data->data());
    const auto at = [&](int x, int y, int z) { return volume.value(frame, (std::size_t(z) * g.dims.y + y) * g.dims.x + x); };
    for (int z = 0; z < g.dims.z; ++z)
        for (int y = 0; y < g.dims.y; ++y)
            for (int x = 0; x < g.dims.x; ++x) {
                const ivec3 p(x, y, z);
                double sum2 = 0.0;
                for (int c = 0; c < 3; ++c) {
                    if (g.dims[c] < 2) continue;
                    ivec3 lo = p, hi = p;
                    lo[c] = std::max(p[c] - 1, 0);
                    hi[c] = std::min(p[c] + 1, g.dims[c] - 1);
                    // The direction matrix is orthonormal: index-axis derivatives over the
                    // spacing are the components in an orthonormal world basis.
                    const double d = (at(hi.x, hi.y, hi.z) - at(lo.x, lo.y, lo.z)) / ((hi[c] - lo[c]) * g.spacing[c]);
                    sum2 += d * d;
                }
                grad[(std::size_t(z) * g.dims.y + y) * g.dims.x + x] = float(std::sqrt(sum2));
            }
    out.frames.push_back(std::move(data));
    out.framePhases = {0.0};
    return out;
}

namespace {

std::pair<double, double> frameRange(const VolumeSequence& s, std::size_t frame) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < s.geometry.voxelCount(); ++i) {
        const double v = s.value(frame, i);
        lo = std::min(lo, v), hi = std::max(hi, v);
    }
    return {lo, hi};
}

}  // namespace

FixedVolume::FixedVolume(const VolumeSequence& mr, std::size_t frame, bool withGradient)
    : mr_(mr), frame_(frame), sampleMr_(mr) {
    if (frame >= mr.frameCount()) throw std::invalid_argument("registration: no such reference frame");
    if (mr.components != 1) throw std::invalid_argument("registration: the reference must have one component");
    if (withGradient) {
        gradient_ = std::make_unique<VolumeSequence>(gradientMagnitude(mr, frame));
        sampleGradient_ = std::make_unique<TrilinearSampler>(*gradient_);
    }
    range_ = frameRange(mr, frame);
}

void FixedVolume::resample(const MovingGrid& grid, const dmat4& referenceFromModality, MetricSamples& out) const {
    const std::size_t n = grid.points.size();
    out.dims = grid.dims;
    out.us = grid.values;
    out.mask = grid.mask;
    out.mr.resize(n);
    out.mrGradient.assign(sampleGradient_ ? n : 0, 0.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
        if (!grid.mask[i]) {
            out.mr[i] = nan;
            continue;
        }
        const dvec3 p = transformPoint(referenceFromModality, grid.points[i]);
        out.mr[i] = sampleMr_(frame_, p, nan);
        if (sampleGradient_) out.mrGradient[i] = (*sampleGradient_)(0, p, 0.0);
    }
}

}  // namespace phasecast::fusion
