#include "fusion/Speckle.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

namespace {

std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16; x *= 0x7feb352dU;
    x ^= x >> 15; x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

// Running-sum box filter along one axis, clamped at the edges.
void boxAlong(std::vector<float>& field, const ivec3& dims, int axis, int radius) {
    if (radius <= 0 || dims[axis] < 2) return;
    const std::size_t stride = axis == 0 ? 1 : axis == 1 ? std::size_t(dims.x) : std::size_t(dims.x) * dims.y;
    const int n = dims[axis];
    const std::size_t lines = field.size() / std::size_t(n);
    std::vector<double> line(n), out(n);
    for (std::size_t l = 0; l < lines; ++l) {
        // Voxel (a + k * stride + b * stride * n) for a < stride: line l is a = l % stride, b = l / stride.
        const std::size_t start = (l / stride) * stride * n + (l % stride);
        for (int k = 0; k < n; ++k) line[k] = field[start + std::size_t(k) * stride];
        for (int k = 0; k < n; ++k) {
            double sum = 0.0;
            int count = 0;
            for (int d = -radius; d <= radius; ++d) {
                const int m = k + d;
                if (m < 0 || m >= n) continue;
                sum += line[m];
                ++count;
            }
            out[k] = sum / count;
        }
        for (int k = 0; k < n; ++k) field[start + std::size_t(k) * stride] = float(out[k]);
    }
}

}  // namespace

std::vector<float> speckleField(const ivec3& dims, const ivec3& radius, std::uint32_t seed) {
    const std::size_t n = std::size_t(dims.x) * dims.y * dims.z;
    std::vector<float> field(n);
    // Rayleigh amplitude sigma * sqrt(-2 ln U) has mean sigma * sqrt(pi / 2); sigma = sqrt(2 / pi)
    // makes the mean 1, so that speckle changes texture, not brightness.
    const double sigma = std::sqrt(2.0 / 3.14159265358979323846);
    const std::uint32_t base = hash32(seed * 0x9e3779b9U + 0x85ebca6bU);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t h = hash32(std::uint32_t(i) * 2654435761U ^ base);
        const double u = (double(h >> 8) + 0.5) / double(1u << 24);  // (0, 1)
        field[i] = float(sigma * std::sqrt(-2.0 * std::log(u)));
    }
    for (int axis = 0; axis < 3; ++axis) boxAlong(field, dims, axis, radius[axis]);
    return field;
}

int speckleRadius(double grainMm, double spacingMm) {
    if (!(grainMm > 0.0) || !(spacingMm > 0.0)) return 0;
    return std::max(0, int(std::lround(0.5 * grainMm / spacingMm - 0.5)));
}

}  // namespace phasecast::fusion
