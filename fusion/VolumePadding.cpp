#include "fusion/VolumePadding.h"

#include "fusion/PerSequenceCache.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phasecast::fusion {

namespace {
// The sample the padding is judged on (as the default transfer function's percentiles take).
constexpr std::size_t PaddingSamples = 200000;

std::vector<double> stridedSamples(const VolumeSequence& s, std::size_t frame, std::size_t maxSamples) {
    const std::size_t n = s.geometry.voxelCount();
    const std::size_t stride = std::max<std::size_t>(1, n / std::max<std::size_t>(maxSamples, 1));
    std::vector<double> values;
    values.reserve(n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride) {
        const double v = s.value(frame, i, 0);
        if (std::isfinite(v)) values.push_back(v);
    }
    return values;
}
}  // namespace

std::optional<double> paddingValue(const VolumeSequence& s, std::size_t frame) {
    const std::vector<double> values = stridedSamples(s, frame, PaddingSamples);
    if (values.empty()) return std::nullopt;
    const double lowest = *std::min_element(values.begin(), values.end());
    const auto count = std::size_t(std::count(values.begin(), values.end(), lowest));
    // More than half: a value that frequent is not a tail of the data's histogram but a fill.
    // All of them: a constant frame is its own data.
    if (2 * count > values.size() && count < values.size()) return lowest;
    return std::nullopt;
}

std::vector<double> signalSamples(const VolumeSequence& s, std::size_t frame, std::size_t maxSamples) {
    std::vector<double> values = stridedSamples(s, frame, maxSamples);
    if (const std::optional<double> padding = paddingValue(s, frame)) std::erase(values, *padding);
    return values;
}

std::pair<dvec3, dvec3> occupiedWorldBounds(const VolumeSequence& s, std::size_t frame) {
    const VolumeGeometry& g = s.geometry;
    const std::optional<double> padding = paddingValue(s, frame);
    if (!padding) return g.worldBounds();
    const auto signal = [&](std::size_t voxel) {
        const double v = s.value(frame, voxel, 0);
        return std::isfinite(v) && v != *padding;
    };
    const dmat4 worldFromIndex = g.worldFromIndex();
    dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    const auto nx = std::size_t(g.dims.x);
    // Row by row: world position is affine along a row, so the first and the last voxel with
    // signal bound every other one of that row.
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j) {
            const std::size_t row = (std::size_t(k) * std::size_t(g.dims.y) + std::size_t(j)) * nx;
            std::size_t first = 0;
            while (first < nx && !signal(row + first)) ++first;
            if (first == nx) continue;
            std::size_t last = nx - 1;
            while (!signal(row + last)) --last;
            for (const std::size_t i : {first, last}) {
                const dvec3 p = transformPoint(worldFromIndex, dvec3(double(i), double(j), double(k)));
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
        }
    if (lo.x > hi.x) return g.worldBounds();
    // Voxel edges: half a voxel beyond the centres, along each axis's extent in the world.
    dvec3 half(0.0);
    for (int c = 0; c < 3; ++c) half += 0.5 * g.spacing[c] * glm::abs(g.direction[c]);
    return {lo - half, hi + half};
}

std::optional<std::pair<dvec3, dvec3>> signalBounds(const std::shared_ptr<const VolumeSequence>& sequence) {
    using Bounds = std::optional<std::pair<dvec3, dvec3>>;
    static PerSequenceCache<Bounds> cache;
    if (std::optional<Bounds> kept = cache.find(sequence)) return *kept;
    if (sequence->frames.empty() || !sequence->frames[0]) return std::nullopt;
    Bounds bounds;
    if (paddingValue(*sequence)) {
        bounds = occupiedWorldBounds(*sequence, 0);
        for (std::size_t f = 1; f < sequence->frames.size(); ++f) {
            if (!sequence->frames[f]) continue;
            const auto [lo, hi] = occupiedWorldBounds(*sequence, f);
            bounds = std::pair{glm::min(bounds->first, lo), glm::max(bounds->second, hi)};
        }
    }
    cache.keep(sequence, bounds);
    return bounds;
}

}  // namespace phasecast::fusion
