#include "fusion/registration/SimilarityMetrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

void MetricSamples::validate(bool needGradient) const {
    const std::size_t n = size();
    if (dims.x < 1 || dims.y < 1 || dims.z < 1) throw std::invalid_argument("metric: empty sample grid");
    if (us.size() != n || mr.size() != n || mask.size() != n || (needGradient && mrGradient.size() != n))
        throw std::invalid_argument("metric: every sample list must have dims.x * dims.y * dims.z entries");
}

namespace {

std::pair<double, double> rangeOf(const MetricSamples& s, const std::vector<double>& v, ValueRange given) {
    if (given.lo < given.hi) return {given.lo, given.hi};
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < v.size(); ++i)
        if (s.counts(i)) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
    return {lo, hi};
}

// The two bins around a value and the weight of the upper one (linear Parzen window).
struct BinWeights {
    int lower;
    double upperWeight;
};

BinWeights binOf(double v, double lo, double hi, int bins) {
    const double c = std::clamp((v - lo) / (hi - lo), 0.0, 1.0) * (bins - 1);
    const int lower = std::min(int(c), bins - 2);
    return {lower, c - lower};
}

double entropyBits(const std::vector<double>& p, double total) {
    double h = 0.0;
    for (double x : p)
        if (x > 0.0) h -= (x / total) * std::log2(x / total);
    return h;
}

}  // namespace

double normalizedMutualInformation(const MetricSamples& s, const NmiOptions& options) {
    s.validate(false);
    const int bins = options.bins;
    if (bins < 2 || bins > 1024) throw std::invalid_argument("nmi: bins must be 2 to 1024");
    const auto [ulo, uhi] = rangeOf(s, s.us, options.usRange);
    const auto [mlo, mhi] = rangeOf(s, s.mr, options.mrRange);
    if (!(ulo < uhi) || !(mlo < mhi)) return 1.0;
    std::vector<double> joint(std::size_t(bins) * bins, 0.0);
    double total = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!s.counts(i)) continue;
        const BinWeights u = binOf(s.us[i], ulo, uhi, bins), m = binOf(s.mr[i], mlo, mhi, bins);
        const double wu[2] = {1.0 - u.upperWeight, u.upperWeight}, wm[2] = {1.0 - m.upperWeight, m.upperWeight};
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) joint[std::size_t(u.lower + a) * bins + (m.lower + b)] += wu[a] * wm[b];
        total += 1.0;
    }
    if (total < 2.0) return 1.0;
    std::vector<double> pu(bins, 0.0), pm(bins, 0.0);
    for (int a = 0; a < bins; ++a)
        for (int b = 0; b < bins; ++b) {
            pu[a] += joint[std::size_t(a) * bins + b];
            pm[b] += joint[std::size_t(a) * bins + b];
        }
    const double hJoint = entropyBits(joint, total);
    return hJoint > 0.0 ? (entropyBits(pu, total) + entropyBits(pm, total)) / hJoint : 1.0;
}

namespace {

// Sums over counted samples of 1, u, m, g and their products, as a summed-volume table (a
// summed-area table per slice stacked along z) so that every box's sums cost eight look-ups.
// Values are centred on their means first: the patch variances are small differences of large
// sums otherwise.
constexpr int SumCount = 10;  // n, u, m, g, uu, mm, gg, um, ug, mg

class PatchSums {
public:
    PatchSums(const MetricSamples& s, const double mean[3])
        : w_(s.dims.x), h_(s.dims.y), d_(s.dims.z), table_(std::size_t(w_ + 1) * (h_ + 1) * (d_ + 1)) {
        for (int z = 0; z < d_; ++z)
            for (int y = 0; y < h_; ++y)
                for (int x = 0; x < w_; ++x) {
                    const std::size_t i = (std::size_t(z) * h_ + y) * w_ + x;
                    std::array<double, SumCount> v{};
                    if (s.counts(i)) {
                        const double u = s.us[i] - mean[0], m = s.mr[i] - mean[1], g = s.mrGradient[i] - mean[2];
                        v = {1.0, u, m, g, u * u, m * m, g * g, u * m, u * g, m * g};
                    }
                    // Inclusion-exclusion over the seven earlier corners of the cell.
                    const auto& a = at(x, y + 1, z + 1);
                    const auto& b = at(x + 1, y, z + 1);
                    const auto& c = at(x + 1, y + 1, z);
                    const auto& ab = at(x, y, z + 1);
                    const auto& ac = at(x, y + 1, z);
                    const auto& bc = at(x + 1, y, z);
                    const auto& abc = at(x, y, z);
                    for (int k = 0; k < SumCount; ++k) v[k] += a[k] + b[k] + c[k] - ab[k] - ac[k] - bc[k] + abc[k];
                    at(x + 1, y + 1, z + 1) = v;
                }
    }
    // Sums over the samples lo..hi (inclusive, clipped by the caller).
    std::array<double, SumCount> box(ivec3 lo, ivec3 hi) const {
        std::array<double, SumCount> r;
        const ivec3 h = hi + 1;
        const auto& p111 = at(h.x, h.y, h.z);
        const auto& p011 = at(lo.x, h.y, h.z);
        const auto& p101 = at(h.x, lo.y, h.z);
        const auto& p110 = at(h.x, h.y, lo.z);
        const auto& p001 = at(lo.x, lo.y, h.z);
        const auto& p010 = at(lo.x, h.y, lo.z);
        const auto& p100 = at(h.x, lo.y, lo.z);
        const auto& p000 = at(lo.x, lo.y, lo.z);
        for (int k = 0; k < SumCount; ++k)
            r[k] = p111[k] - p011[k] - p101[k] - p110[k] + p001[k] + p010[k] + p100[k] - p000[k];
        return r;
    }

private:
    std::array<double, SumCount>& at(int x, int y, int z) { return table_[(std::size_t(z) * (h_ + 1) + y) * (w_ + 1) + x]; }
    const std::array<double, SumCount>& at(int x, int y, int z) const {
        return table_[(std::size_t(z) * (h_ + 1) + y) * (w_ + 1) + x];
    }
    int w_, h_, d_;
    std::vector<std::array<double, SumCount>> table_;
};

// Variance of the US in the patch and the part of it a least-squares a*m + b*g + c explains.
std::pair<double, double> patchVariances(const std::array<double, SumCount>& S) {
    const double n = S[0];
    const double mu = S[1] / n, mm = S[2] / n, mg = S[3] / n;
    const double vu = S[4] / n - mu * mu;
    const double cmm = S[5] / n - mm * mm, cgg = S[6] / n - mg * mg, cmg = S[9] / n - mm * mg;
    const double cum = S[7] / n - mu * mm, cug = S[8] / n - mu * mg;
    if (!(vu > 1e-12)) return {0.0, 0.0};
    double explained = 0.0;
    const double det = cmm * cgg - cmg * cmg;
    if (det > 1e-9 * cmm * cgg && det > 0.0) {
        const double a = (cgg * cum - cmg * cug) / det, b = (cmm * cug - cmg * cum) / det;
        explained = a * cum + b * cug;
    } else if (cmm >= cgg && cmm > 1e-12) {
        explained = cum * cum / cmm;
    } else if (cgg > 1e-12) {
        explained = cug * cug / cgg;
    }
    return {vu, std::clamp(explained, 0.0, vu)};
}

}  // namespace

double linearCorrelationOfLinearCombination(const MetricSamples& s, const Lc2Options& options) {
    s.validate(true);
    const int r = options.patchRadius;
    if (r < 1 || r > 256) throw std::invalid_argument("lc2: the patch radius must be 1 to 256 samples");
    const int rz = options.slicewise || s.dims.z == 1 ? 0 : r;
    const int full = (2 * r + 1) * (2 * r + 1) * (2 * rz + 1);
    const int minimum = options.minPatchSamples > 0 ? options.minPatchSamples : std::max(3, full / 2);
    double mean[3] = {0.0, 0.0, 0.0}, n = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s.counts(i)) mean[0] += s.us[i], mean[1] += s.mr[i], mean[2] += s.mrGradient[i], n += 1.0;
    if (n == 0.0) return 0.0;
    for (double& m : mean) m /= n;
    const PatchSums sums(s, mean);
    const ivec3 radius(r, r, rz), last = s.dims - 1;
    double sumVariance = 0.0, sumExplained = 0.0;
    for (int z = 0; z < s.dims.z; ++z)
        for (int y = 0; y < s.dims.y; ++y)
            for (int x = 0; x < s.dims.x; ++x) {
                if (!s.counts((std::size_t(z) * s.dims.y + y) * s.dims.x + x)) continue;
                const ivec3 p(x, y, z);
                const auto S = sums.box(glm::max(p - radius, ivec3(0)), glm::min(p + radius, last));
                if (S[0] < minimum) continue;
                const auto [variance, explained] = patchVariances(S);
                sumVariance += variance;
                sumExplained += explained;
            }
    return sumVariance > 0.0 ? sumExplained / sumVariance : 0.0;
}

}  // namespace phasecast::fusion
