#include "fusion/registration/GridFilters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

namespace {

std::size_t sampleCount(ivec3 dims) { return std::size_t(dims.x) * dims.y * dims.z; }

// Calls f(first index, stride, length) for every line of the grid along `axis`.
template <typename F>
void forEachLine(ivec3 dims, int axis, F&& f) {
    const std::size_t stride = axis == 0 ? 1 : axis == 1 ? std::size_t(dims.x) : std::size_t(dims.x) * dims.y;
    for (int z = 0; z < (axis == 2 ? 1 : dims.z); ++z)
        for (int y = 0; y < (axis == 1 ? 1 : dims.y); ++y)
            for (int x = 0; x < (axis == 0 ? 1 : dims.x); ++x)
                f((std::size_t(z) * dims.y + y) * dims.x + x, stride, dims[axis]);
}

void convolveAxis(std::vector<float>& v, ivec3 dims, int axis, const std::vector<double>& kernel) {
    const int r = int(kernel.size() / 2);
    std::vector<double> line;
    forEachLine(dims, axis, [&](std::size_t first, std::size_t stride, int n) {
        line.assign(std::size_t(n), 0.0);
        for (int i = 0; i < n; ++i)
            for (int k = -r; k <= r; ++k) line[i] += kernel[k + r] * v[first + std::size_t(std::clamp(i + k, 0, n - 1)) * stride];
        for (int i = 0; i < n; ++i) v[first + std::size_t(i) * stride] = float(line[i]);
    });
}

std::vector<double> gaussianKernel(double sigma) {
    const int r = std::max(1, int(std::ceil(3.0 * sigma)));
    std::vector<double> k(std::size_t(2 * r + 1));
    double sum = 0.0;
    for (int i = -r; i <= r; ++i) sum += k[i + r] = std::exp(-0.5 * i * i / (sigma * sigma));
    for (double& w : k) w /= sum;
    return k;
}

void smoothAll(std::vector<float>& v, ivec3 dims, dvec3 sigma) {
    for (int axis = 0; axis < 3; ++axis)
        if (sigma[axis] > 0.0 && dims[axis] > 1) convolveAxis(v, dims, axis, gaussianKernel(sigma[axis]));
}

// Box erosion (keep where every sample of the window is set) or dilation (any), per axis.
std::vector<std::uint8_t> boxMorphology(const std::vector<std::uint8_t>& mask, ivec3 dims, ivec3 radius, bool erode,
                                        bool faceIsOutside) {
    if (mask.size() != sampleCount(dims)) throw std::invalid_argument("mask: one flag per sample expected");
    std::vector<std::uint8_t> out(mask.size());
    for (std::size_t i = 0; i < mask.size(); ++i) out[i] = mask[i] != 0;
    std::vector<int> prefix;
    for (int axis = 0; axis < 3; ++axis) {
        const int r = radius[axis];
        if (r <= 0) continue;
        forEachLine(dims, axis, [&](std::size_t first, std::size_t stride, int n) {
            prefix.assign(std::size_t(n) + 1, 0);
            for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + out[first + std::size_t(i) * stride];
            for (int i = 0; i < n; ++i) {
                const int lo = i - r, hi = i + r;
                const int a = std::max(lo, 0), b = std::min(hi, n - 1);
                const int set = prefix[b + 1] - prefix[a];
                const bool inside = faceIsOutside ? lo >= 0 && hi < n && set == 2 * r + 1 : set == b - a + 1;
                out[first + std::size_t(i) * stride] = erode ? inside : set > 0;
            }
        });
    }
    return out;
}

}  // namespace

void gaussianSmooth(std::vector<float>& values, ivec3 dims, dvec3 sigma, const std::vector<std::uint8_t>& mask) {
    const std::size_t n = sampleCount(dims);
    if (values.size() != n || (!mask.empty() && mask.size() != n)) throw std::invalid_argument("smoothing: one value per sample expected");
    if (mask.empty()) return smoothAll(values, dims, sigma);
    std::vector<float> weight(n);
    for (std::size_t i = 0; i < n; ++i) {
        weight[i] = mask[i] ? 1.0f : 0.0f;
        values[i] *= weight[i];
    }
    smoothAll(values, dims, sigma);
    smoothAll(weight, dims, sigma);
    for (std::size_t i = 0; i < n; ++i) values[i] = weight[i] > 1e-6f ? values[i] / weight[i] : 0.0f;
}

std::vector<std::uint8_t> erodeMask(const std::vector<std::uint8_t>& mask, ivec3 dims, ivec3 radius, bool faceIsOutside) {
    return boxMorphology(mask, dims, radius, true, faceIsOutside);
}

std::vector<std::uint8_t> dilateMask(const std::vector<std::uint8_t>& mask, ivec3 dims, ivec3 radius) {
    return boxMorphology(mask, dims, radius, false, true);
}

}  // namespace phasecast::fusion
