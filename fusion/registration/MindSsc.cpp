// MIND-SSC descriptors and their similarity (declared in SimilarityMetrics.h): Heinrich et al.,
// "Towards realtime multimodal fusion for image-guided interventions using self-similarities",
// MICCAI 2013. Computed on the registration's sample grid itself, for the ultrasound and for the
// MR resliced at the same samples, so that planes and volumes share the code and a rotated pose
// rotates the neighbourhood with the image.
#include "fusion/registration/SimilarityMetrics.h"

#include "fusion/registration/GridFilters.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

namespace {

std::size_t indexOf(ivec3 p, ivec3 dims) { return (std::size_t(p.z) * dims.y + p.y) * dims.x + p.x; }

// In place: the mean over the box of half widths `radius` about each sample, clipped at the
// grid's faces (separable: one running sum per axis).
void boxMean(std::vector<double>& v, ivec3 dims, ivec3 radius) {
    std::vector<double> line, sums;
    for (int axis = 0; axis < 3; ++axis) {
        const int r = radius[axis], n = dims[axis];
        if (r == 0 || n == 1) continue;
        ivec3 step(0);
        step[axis] = 1;
        ivec3 other = dims;
        other[axis] = 1;
        line.resize(std::size_t(n));
        sums.resize(std::size_t(n) + 1);
        for (int c = 0; c < other.z; ++c)
            for (int b = 0; b < other.y; ++b)
                for (int a = 0; a < other.x; ++a) {
                    const ivec3 base(a, b, c);
                    sums[0] = 0.0;
                    for (int i = 0; i < n; ++i) sums[i + 1] = sums[i] + v[indexOf(base + step * i, dims)];
                    for (int i = 0; i < n; ++i) {
                        const int lo = std::max(i - r, 0), hi = std::min(i + r, n - 1);
                        line[i] = (sums[hi + 1] - sums[lo]) / double(hi - lo + 1);
                    }
                    for (int i = 0; i < n; ++i) v[indexOf(base + step * i, dims)] = line[i];
                }
    }
}

}  // namespace

std::vector<float> mindSscDescriptors(const std::vector<double>& values, const std::vector<std::uint8_t>& valid, ivec3 dims,
                                      const MindOptions& options, int* channels) {
    const std::size_t n = std::size_t(dims.x) * dims.y * dims.z;
    if (values.size() != n || valid.size() != n) throw std::invalid_argument("mind: one value and one flag per sample expected");
    if (options.distance < 1 || options.patchRadius < 0) throw std::invalid_argument("mind: distance >= 1, patch radius >= 0");
    const bool plane = dims.z == 1;
    const int d = options.distance;
    std::vector<ivec3> six{{d, 0, 0}, {-d, 0, 0}, {0, d, 0}, {0, -d, 0}};
    if (!plane) six.insert(six.end(), {ivec3(0, 0, d), ivec3(0, 0, -d)});
    // Pairs of neighbours that are not opposite: 12 of the six-neighbourhood, 4 of the four.
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i < int(six.size()); ++i)
        for (int j = i + 1; j < int(six.size()); ++j)
            if (i / 2 != j / 2) pairs.emplace_back(i, j);
    const int c = int(pairs.size());
    *channels = c;
    std::vector<double> image(n);
    for (std::size_t i = 0; i < n; ++i) image[i] = valid[i] ? values[i] : 0.0;
    const ivec3 last = dims - 1, radius(options.patchRadius, options.patchRadius, plane ? 0 : options.patchRadius);
    const auto clampTo = [&](ivec3 p) { return glm::clamp(p, ivec3(0), last); };
    std::vector<float> out(n * std::size_t(c));
    std::vector<double> sq(n);
    for (int k = 0; k < c; ++k) {
        const ivec3 a = six[pairs[k].first], b = six[pairs[k].second], delta = a - b;
        // D(x) = sum over the patch of (I(x + p + a) - I(x + p + b))^2: the box mean of
        // (I(y + a - b) - I(y))^2, read at y = x + b.
        for (int z = 0; z < dims.z; ++z)
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x) {
                    const ivec3 p(x, y, z);
                    const double e = image[indexOf(clampTo(p + delta), dims)] - image[indexOf(p, dims)];
                    sq[indexOf(p, dims)] = e * e;
                }
        boxMean(sq, dims, radius);
        for (int z = 0; z < dims.z; ++z)
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x) {
                    const ivec3 p(x, y, z);
                    out[indexOf(p, dims) * c + k] = float(sq[indexOf(clampTo(p + b), dims)]);
                }
    }
    // V(x), the mean distance, bounded about its global mean so that flat regions (V -> 0) do
    // not turn noise into full-contrast descriptors.
    double meanV = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        double v = 0.0;
        for (int k = 0; k < c; ++k) v += out[i * c + k];
        meanV += v / c;
    }
    meanV = std::max(meanV / double(n), 1e-12);
    for (std::size_t i = 0; i < n; ++i) {
        float* f = &out[i * c];
        double v = 0.0;
        for (int k = 0; k < c; ++k) v += f[k];
        v = std::clamp(v / c, 1e-3 * meanV, 1e3 * meanV);
        float largest = 0.0f;
        for (int k = 0; k < c; ++k) largest = std::max(largest, f[k] = float(std::exp(-f[k] / v)));
        for (int k = 0; k < c; ++k) f[k] /= largest;  // largest >= exp(-1000) > 0
    }
    return out;
}

namespace {

double meanDescriptorAgreement(const std::vector<float>& us, const std::vector<float>& mr, const std::vector<std::uint8_t>& valid,
                               int channels) {
    double sum = 0.0;
    std::size_t counted = 0;
    for (std::size_t i = 0; i < valid.size(); ++i) {
        if (!valid[i]) continue;
        double d = 0.0;
        for (int k = 0; k < channels; ++k) d += std::abs(double(us[i * channels + k]) - mr[i * channels + k]);
        sum += d / channels;
        ++counted;
    }
    return counted ? 1.0 - sum / double(counted) : 0.0;
}

std::vector<std::uint8_t> countedSamples(const MetricSamples& s) {
    std::vector<std::uint8_t> valid(s.size());
    for (std::size_t i = 0; i < valid.size(); ++i) valid[i] = s.counts(i) ? 1 : 0;
    return valid;
}

}  // namespace

std::vector<std::uint8_t> mindCountedSamples(const std::vector<std::uint8_t>& valid, ivec3 dims, const MindOptions& o) {
    const int reach = o.distance + o.patchRadius;
    return erodeMask(valid, dims, ivec3(reach, reach, dims.z > 1 ? reach : 0), false);
}

namespace {

}  // namespace

double mindSscSimilarity(const MetricSamples& s, const MindOptions& options) {
    s.validate(false);
    const std::vector<std::uint8_t> valid = countedSamples(s);
    int channels = 0;
    const std::vector<float> us = mindSscDescriptors(s.us, valid, s.dims, options, &channels);
    const std::vector<float> mr = mindSscDescriptors(s.mr, valid, s.dims, options, &channels);
    return meanDescriptorAgreement(us, mr, mindCountedSamples(valid, s.dims, options), channels);
}

double mindSscSimilarity(const MetricSamples& s, const std::vector<float>& usDescriptors, int channels, const MindOptions& options) {
    s.validate(false);
    if (usDescriptors.size() != s.size() * std::size_t(channels)) throw std::invalid_argument("mind: descriptors do not match the samples");
    const std::vector<std::uint8_t> valid = countedSamples(s);
    int mrChannels = 0;
    const std::vector<float> mr = mindSscDescriptors(s.mr, valid, s.dims, options, &mrChannels);
    if (mrChannels != channels) throw std::invalid_argument("mind: descriptors of another neighbourhood");
    return meanDescriptorAgreement(usDescriptors, mr, mindCountedSamples(valid, s.dims, options), channels);
}

}  // namespace phasecast::fusion
