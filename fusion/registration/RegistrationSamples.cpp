#include "fusion/registration/RegistrationSamples.h"

#include "fusion/registration/GridFilters.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>

namespace phasecast::fusion {

namespace {

// The frame's support: the sector (or every voxel), one-voxel holes closed, eroded by erodeMm.
std::vector<std::uint8_t> supportOf(const VolumeGeometry& g, const dmat4& modalityFromIndex, const std::vector<std::uint8_t>& sector,
                                    double erodeMm) {
    std::vector<std::uint8_t> support = sector.empty() ? std::vector<std::uint8_t>(g.voxelCount(), 1) : sector;
    if (!(erodeMm > 0.0)) return support;
    const bool plane = g.dims.z == 1;
    const ivec3 one(1, 1, plane ? 0 : 1);
    ivec3 radius(0);
    for (int axis = 0; axis < (plane ? 2 : 3); ++axis)
        radius[axis] = int(std::ceil(erodeMm / glm::length(dvec3(modalityFromIndex[axis])) - 1e-9));
    support = erodeMask(dilateMask(support, g.dims, one), g.dims, one, false);
    return erodeMask(support, g.dims, radius);
}

MovingGrid gaussianLevel(const VolumeSequence& images, std::size_t frame, const dmat4& modalityFromIndex,
                         const std::vector<std::uint8_t>& sector, int factor, const PyramidOptions& pyramid) {
    const VolumeGeometry& g = images.geometry;
    const ivec3 f(factor, factor, g.dims.z > 1 ? factor : 1);
    const std::vector<std::uint8_t> support = supportOf(g, modalityFromIndex, sector, pyramid.supportErosionMm);
    std::vector<float> values(g.voxelCount());
    for (std::size_t v = 0; v < values.size(); ++v) values[v] = float(images.value(frame, v));
    const dvec3 sigma = factor > 1 ? 0.5 * dvec3(f) * dvec3(1.0, 1.0, g.dims.z > 1 ? 1.0 : 0.0) : dvec3(0.0);
    if (factor > 1) gaussianSmooth(values, g.dims, sigma, support);
    MovingGrid out;
    out.dims = glm::max(g.dims / f, ivec3(1));
    const std::size_t n = std::size_t(out.dims.x) * out.dims.y * out.dims.z;
    out.points.resize(n);
    out.values.resize(n);
    out.mask.resize(n);
    const auto step = [&](int axis) { return glm::length(dvec3(modalityFromIndex[axis])) * f[axis]; };
    out.spacingMm = std::min({step(0), step(1), g.dims.z > 1 ? step(2) : INFINITY});
    out.smoothingMm = factor > 1 ? 0.5 * out.spacingMm : 0.0;
    out.modalityFromGrid = modalityFromIndex * glm::translate(dmat4(1.0), dvec3(f / 2)) * glm::scale(dmat4(1.0), dvec3(f));
    for (int z = 0; z < out.dims.z; ++z)
        for (int y = 0; y < out.dims.y; ++y)
            for (int x = 0; x < out.dims.x; ++x) {
                const std::size_t k = (std::size_t(z) * out.dims.y + y) * out.dims.x + x;
                const ivec3 p = ivec3(x, y, z) * f + f / 2;
                const std::size_t v = (std::size_t(p.z) * g.dims.y + p.y) * g.dims.x + p.x;
                out.values[k] = values[v];
                out.mask[k] = support[v];
                out.points[k] = transformPoint(modalityFromIndex, dvec3(p));
            }
    return out;
}

}  // namespace

MovingGrid movingGrid(const VolumeSequence& images, std::size_t frame, const dmat4& modalityFromIndex,
                      const std::vector<std::uint8_t>& sector, int factor, const PyramidOptions& pyramid) {
    const VolumeGeometry& g = images.geometry;
    if (factor < 1) throw std::invalid_argument("registration: the coarsening factor must be at least 1");
    if (frame >= images.frameCount()) throw std::invalid_argument("registration: no such moving frame");
    if (!sector.empty() && sector.size() != g.voxelCount())
        throw std::invalid_argument("registration: the sector mask must have one entry per pixel");
    if (pyramid.gaussian) return gaussianLevel(images, frame, modalityFromIndex, sector, factor, pyramid);
    const std::vector<std::uint8_t> support =
        pyramid.supportErosionMm > 0.0 ? supportOf(g, modalityFromIndex, sector, pyramid.supportErosionMm) : sector;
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
    out.modalityFromGrid = modalityFromIndex * glm::translate(dmat4(1.0), 0.5 * dvec3(f - 1)) * glm::scale(dmat4(1.0), dvec3(f));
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
                            if (!support.empty() && support[v] == 0) continue;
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
    : mr_(mr), frame_(frame), withGradient_(withGradient), indexFromWorld_(glm::inverse(mr.geometry.worldFromIndex())) {
    if (frame >= mr.frameCount()) throw std::invalid_argument("registration: no such reference frame");
    if (mr.components != 1) throw std::invalid_argument("registration: the reference must have one component");
    range_ = frameRange(mr, frame);
}

const FixedVolume::Level& FixedVolume::level(double sigmaMm) const {
    for (const auto& l : levels_)
        if (std::abs(l->sigmaMm - sigmaMm) < 1e-9) return *l;
    const VolumeGeometry& g = mr_.geometry;
    VolumeSequence smoothed;
    smoothed.geometry = g;
    smoothed.scalarType = ScalarType::Float32;
    auto data = std::make_shared<std::vector<std::byte>>(g.voxelCount() * sizeof(float));
    auto* v = reinterpret_cast<float*>(data->data());
    for (std::size_t i = 0; i < g.voxelCount(); ++i) v[i] = float(mr_.value(frame_, i));
    if (sigmaMm > 0.0) {
        std::vector<float> values(v, v + g.voxelCount());
        gaussianSmooth(values, g.dims, sigmaMm / g.spacing);
        std::copy(values.begin(), values.end(), v);
    }
    smoothed.frames.push_back(data);
    smoothed.framePhases = {0.0};
    auto l = std::make_unique<Level>();
    l->sigmaMm = sigmaMm;
    const int c = withGradient_ ? 2 : 1;
    l->channels.resize(g.voxelCount() * c);
    std::optional<VolumeSequence> gradient;
    if (withGradient_) gradient = gradientMagnitude(smoothed, 0);
    for (std::size_t i = 0; i < g.voxelCount(); ++i) {
        l->channels[i * c] = v[i];
        if (gradient) l->channels[i * c + 1] = float(gradient->value(0, i));
    }
    levels_.push_back(std::move(l));
    return *levels_.back();
}

std::vector<float> FixedVolume::smoothedValues(double sigmaMm) const {
    const Level& l = level(sigmaMm);
    const std::size_t c = withGradient_ ? 2 : 1, n = mr_.geometry.voxelCount();
    std::vector<float> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = l.channels[i * c];
    return out;
}

void FixedVolume::resample(const MovingGrid& grid, const dmat4& referenceFromModality, MetricSamples& out) const {
    const std::size_t n = grid.points.size();
    out.dims = grid.dims;
    out.us = grid.values;
    out.mask = grid.mask;
    out.mr.resize(n);
    out.mrGradient.assign(withGradient_ ? n : 0, 0.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Level& l = level(grid.smoothingMm);
    const int c = withGradient_ ? 2 : 1;
    const ivec3 dims = mr_.geometry.dims;
    // The trilinear convention of fusion's TrilinearSampler: outside beyond the outer half
    // voxel, clamped to the outermost voxel centres inside it.
    const dmat4 indexFromModality = indexFromWorld_ * referenceFromModality;
    for (std::size_t i = 0; i < n; ++i) {
        out.mr[i] = nan;
        if (!grid.mask[i]) continue;
        const dvec3 index = transformPoint(indexFromModality, grid.points[i]);
        if (!(index.x >= -0.5 && index.x <= dims.x - 0.5 && index.y >= -0.5 && index.y <= dims.y - 0.5 && index.z >= -0.5 &&
              index.z <= dims.z - 0.5))
            continue;
        const dvec3 p = glm::clamp(index, dvec3(0.0), dvec3(dims - 1));
        const ivec3 i0 = glm::min(ivec3(glm::floor(p)), glm::max(dims - 2, ivec3(0)));
        const dvec3 t = p - dvec3(i0);
        const ivec3 i1 = glm::min(i0 + 1, dims - 1);
        double value[2] = {0.0, 0.0};
        for (int corner = 0; corner < 8; ++corner) {
            const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
            const double w = (dx ? t.x : 1.0 - t.x) * (dy ? t.y : 1.0 - t.y) * (dz ? t.z : 1.0 - t.z);
            if (w == 0.0) continue;
            const std::size_t v = (std::size_t(dz ? i1.z : i0.z) * dims.y + (dy ? i1.y : i0.y)) * dims.x + (dx ? i1.x : i0.x);
            for (int k = 0; k < c; ++k) value[k] += w * l.channels[v * c + k];
        }
        out.mr[i] = value[0];
        if (withGradient_) out.mrGradient[i] = value[1];
    }
}

}  // namespace phasecast::fusion
