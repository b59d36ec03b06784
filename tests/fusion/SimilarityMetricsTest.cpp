// NMI and LC² against values worked out by hand on tiny images (the working is in the
// comments), and their masking: samples outside the sector or outside the MR do not count.
#include "fusion/registration/SimilarityMetrics.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace phasecast;
using fusion::MetricSamples;

namespace {

MetricSamples samples(ivec3 dims, std::vector<double> us, std::vector<double> mr, std::vector<double> g = {}) {
    MetricSamples s;
    s.dims = dims;
    s.us = std::move(us);
    s.mr = std::move(mr);
    s.mrGradient = g.empty() ? std::vector<double>(s.us.size(), 0.0) : std::move(g);
    s.mask.assign(s.us.size(), 1);
    return s;
}

double nmi(const MetricSamples& s, int bins, fusion::ValueRange us = {}, fusion::ValueRange mr = {}) {
    fusion::NmiOptions o;
    o.bins = bins;
    o.usRange = us;
    o.mrRange = mr;
    return fusion::normalizedMutualInformation(s, o);
}

double lc2(const MetricSamples& s, int radius, int minSamples, bool slicewise = false) {
    fusion::Lc2Options o;
    o.patchRadius = radius;
    o.minPatchSamples = minSamples;
    o.slicewise = slicewise;
    return fusion::linearCorrelationOfLinearCombination(s, o);
}

}  // namespace

TEST(NormalizedMutualInformation, IdenticalImagesGiveTwoIndependentOnesGiveOne) {
    // Two bins: H(US) = H(MR) = 1 bit; identical: H(joint) = 1 -> 2; independent: H(joint) = 2 -> 1.
    EXPECT_NEAR(nmi(samples({4, 1, 1}, {0, 0, 1, 1}, {0, 0, 1, 1}), 2), 2.0, 1e-12);
    EXPECT_NEAR(nmi(samples({4, 1, 1}, {0, 0, 1, 1}, {0, 1, 0, 1}), 2), 1.0, 1e-12);
    // NMI sees any one-to-one intensity mapping as a perfect match (here an inversion).
    EXPECT_NEAR(nmi(samples({4, 1, 1}, {0, 0, 1, 1}, {7, 7, 3, 3}), 2), 2.0, 1e-12);
}

TEST(NormalizedMutualInformation, HandComputedUnevenHistogram) {
    // US 0 0 0 1, MR 0 0 1 1: joint counts (0,0):2 (0,1):1 (1,1):1 -> H = 1.5 bits;
    // H(US) = -(3/4 log2 3/4 + 1/4 log2 1/4); H(MR) = 1.
    const double hu = -(0.75 * std::log2(0.75) + 0.25 * std::log2(0.25));
    EXPECT_NEAR(nmi(samples({2, 2, 1}, {0, 0, 0, 1}, {0, 0, 1, 1}), 2), (hu + 1.0) / 1.5, 1e-12);
}

TEST(NormalizedMutualInformation, ParzenWeightsSplitAValueBetweenTwoBinCentres) {
    // Three bins with centres 0, 1, 2 for both images. US 0.5 lies halfway between the first two
    // centres: samples (0,0), (0.5,2), (2,2) give joint weights (0,0):1 (0,2):1/2 (1,2):1/2
    // (2,2):1 over 3 samples; US marginal 3/2, 1/2, 1; MR marginal 1, 0, 2.
    const auto h = [](std::initializer_list<double> w) {
        double s = 0.0;
        for (double x : w) s -= x / 3.0 * std::log2(x / 3.0);
        return s;
    };
    const double expected = (h({1.5, 0.5, 1.0}) + h({1.0, 2.0})) / h({1.0, 0.5, 0.5, 1.0});
    EXPECT_NEAR(nmi(samples({3, 1, 1}, {0, 0.5, 2}, {0, 2, 2}), 3, {0, 2}, {0, 2}), expected, 1e-12);
    EXPECT_NEAR(expected, 1.23935, 1e-5);  // the same by hand with a calculator
}

TEST(NormalizedMutualInformation, OnlySectorAndMrOverlapCount) {
    MetricSamples s = samples({6, 1, 1}, {0, 0, 1, 1, 5, 9}, {0, 0, 1, 1, 0, NAN});
    s.mask[4] = 0;  // outside the fan: its (5, 0) would spoil the perfect match
    // sample 5 lies outside the MR (NaN)
    EXPECT_NEAR(nmi(s, 2), 2.0, 1e-12);
    s.mask[4] = 1;
    EXPECT_LT(nmi(s, 2), 1.99);
}

TEST(Lc2, ExactLinearCombinationOfMrAndGradientIsOne) {
    // US = 2 MR + 1 |grad MR| - 1 on every sample: every patch is explained fully.
    EXPECT_NEAR(lc2(samples({2, 2, 1}, {1, 2, 3, 4}, {1, 1, 2, 2}, {0, 1, 0, 1}), 1, 2), 1.0, 1e-12);
}

TEST(Lc2, HandComputedSinglePatchWithoutGradient) {
    // A 3x3 patch covers the whole 2x2 image for every sample. US 1 2 3 4 on MR 1 1 2 2:
    // slope cov/var = 2/1 = 2, residuals -1/2 1/2 -1/2 1/2, SSres = 1, SStot = 5: 1 - 1/5.
    EXPECT_NEAR(lc2(samples({2, 2, 1}, {1, 2, 3, 4}, {1, 1, 2, 2}), 1, 2), 0.8, 1e-12);
}

TEST(Lc2, PatchesAreWeightedByTheirUltrasoundVariance) {
    // 3x1, radius 1: the patches are {0,1}, {0,1,2}, {1,2}. US 0 1 0, MR 0 1 2.
    // Two-sample patches are fitted exactly: variance 1/4, explained 1/4 each.
    // The middle patch: cov(US, MR) = 1/3 - 1/3 * 1 = 0, explains nothing of variance 2/9.
    // LC² = (1/4 + 0 + 1/4) / (1/4 + 2/9 + 1/4) = 18/26.
    EXPECT_NEAR(lc2(samples({3, 1, 1}, {0, 1, 0}, {0, 1, 2}), 1, 2), 18.0 / 26.0, 1e-12);
    // With at least 3 samples per patch only the middle one is left, and it explains nothing.
    EXPECT_NEAR(lc2(samples({3, 1, 1}, {0, 1, 0}, {0, 1, 2}), 1, 3), 0.0, 1e-12);
}

TEST(Lc2, OnlySectorAndMrOverlapCountAndPatchesStayInTheirSlice) {
    // The 2x2 image of the single-patch test with a third column that must not count.
    MetricSamples s = samples({3, 2, 1}, {1, 2, 50, 3, 4, -7}, {1, 1, 0, 2, 2, NAN});
    s.mask[2] = 0;
    EXPECT_NEAR(lc2(s, 1, 2), 0.8, 1e-12);
    // Two slices of a 3D grid, slice-wise: patches are 2D, so the second slice's values do not mix in.
    MetricSamples v = samples({2, 2, 2}, {1, 2, 3, 4, 1, 2, 3, 4}, {1, 1, 2, 2, 4, 3, 2, 1});
    // Slice 1 has US = 5 - MR exactly (explained fully, same variance 5/4 per patch):
    // (4 * 5/4 * 0.8 + 4 * 5/4 * 1) / (8 * 5/4) = 0.9.
    EXPECT_NEAR(lc2(v, 1, 2, true), 0.9, 1e-12);
}

TEST(Lc2, ConstantUltrasoundCarriesNoWeight) {
    EXPECT_EQ(lc2(samples({2, 2, 1}, {3, 3, 3, 3}, {1, 2, 3, 4}), 1, 2), 0.0);
}

namespace {

// LC² by its definition, independently of the summed-volume tables: for every counted sample,
// gather its (2r+1)^3 patch (clipped at the faces), solve the 3x3 normal equations of
// US ~ a MR + b |grad MR| + c by Cramer's rule, and sum the patch variances and the residual
// variances; LC² = sum(var * (1 - residual / var)) / sum(var).
double bruteForceLc2(const MetricSamples& s, int r) {
    double sumVar = 0.0, sumWeighted = 0.0;
    const int full = (2 * r + 1) * (2 * r + 1) * (s.dims.z > 1 ? 2 * r + 1 : 1);
    for (int z = 0; z < s.dims.z; ++z)
        for (int y = 0; y < s.dims.y; ++y)
            for (int x = 0; x < s.dims.x; ++x) {
                if (!s.counts((std::size_t(z) * s.dims.y + y) * s.dims.x + x)) continue;
                std::vector<std::array<double, 3>> rows;
                std::vector<double> u;
                for (int dz = -r; dz <= r; ++dz)
                    for (int dy = -r; dy <= r; ++dy)
                        for (int dx = -r; dx <= r; ++dx) {
                            const int px = x + dx, py = y + dy, pz = z + dz;
                            if (px < 0 || py < 0 || pz < 0 || px >= s.dims.x || py >= s.dims.y || pz >= s.dims.z) continue;
                            const std::size_t i = (std::size_t(pz) * s.dims.y + py) * s.dims.x + px;
                            if (!s.counts(i)) continue;
                            rows.push_back({s.mr[i], s.mrGradient[i], 1.0});
                            u.push_back(s.us[i]);
                        }
                if (int(u.size()) < std::max(3, full / 2)) continue;
                const double n = double(u.size());
                double mean = 0.0;
                for (double v : u) mean += v / n;
                double var = 0.0;
                for (double v : u) var += (v - mean) * (v - mean) / n;
                if (var <= 1e-12) continue;
                double A[3][3] = {}, b[3] = {};
                for (std::size_t k = 0; k < u.size(); ++k)
                    for (int i = 0; i < 3; ++i) {
                        b[i] += rows[k][i] * u[k];
                        for (int j = 0; j < 3; ++j) A[i][j] += rows[k][i] * rows[k][j];
                    }
                const auto det3 = [](const double m[3][3]) {
                    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
                };
                const double d = det3(A);
                double coef[3];
                for (int c = 0; c < 3; ++c) {
                    double m[3][3];
                    for (int i = 0; i < 3; ++i)
                        for (int j = 0; j < 3; ++j) m[i][j] = j == c ? b[i] : A[i][j];
                    coef[c] = det3(m) / d;
                }
                double residual = 0.0;
                for (std::size_t k = 0; k < u.size(); ++k) {
                    const double e = u[k] - (coef[0] * rows[k][0] + coef[1] * rows[k][1] + coef[2]);
                    residual += e * e / n;
                }
                sumVar += var;
                sumWeighted += var * (1.0 - residual / var);
            }
    return sumVar > 0.0 ? sumWeighted / sumVar : 0.0;
}

// A 3D grid of seeded pseudo-random MR and gradient values (independent, so that every patch's
// normal equations are well conditioned), some samples out of the sector and some outside the MR.
MetricSamples randomVolume(ivec3 dims, std::uint32_t seed) {
    MetricSamples s;
    s.dims = dims;
    const std::size_t n = std::size_t(dims.x) * dims.y * dims.z;
    std::uint32_t state = seed;
    const auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return double(state >> 8) / double(1u << 24);
    };
    for (std::size_t i = 0; i < n; ++i) {
        s.mr.push_back(next() * 100.0);
        s.mrGradient.push_back(next() * 20.0);
        s.us.push_back(next() * 50.0);
        s.mask.push_back(i % 11 == 3 ? 0 : 1);
    }
    s.mr[5] = NAN;
    return s;
}

}  // namespace

TEST(Lc2, VolumePatchesMatchABruteForceLeastSquaresReference) {
    // The summed-volume tables against the definition, on 3D patches of a 6x5x4 grid.
    const MetricSamples s = randomVolume({6, 5, 4}, 7);
    const double reference = bruteForceLc2(s, 1);
    EXPECT_GT(reference, 0.05);
    EXPECT_LT(reference, 0.95);
    EXPECT_NEAR(lc2(s, 1, 0), reference, 1e-9);
    EXPECT_NEAR(lc2(s, 2, 0), bruteForceLc2(s, 2), 1e-9);
}

TEST(Lc2, UltrasoundThatIsALinearFunctionOfMrAndGradientIsOneInVolumes) {
    // US = 0.7 MR - 2 |grad MR| + 5 on every sample of a 3D grid: every 3D patch is explained.
    MetricSamples s = randomVolume({6, 5, 4}, 9);
    for (std::size_t i = 0; i < s.size(); ++i) s.us[i] = 0.7 * s.mr[i] - 2.0 * s.mrGradient[i] + 5.0;
    EXPECT_NEAR(lc2(s, 1, 0), 1.0, 1e-9);
    EXPECT_NEAR(bruteForceLc2(s, 1), 1.0, 1e-9);
    // US = a MR + b alone (no gradient term) is explained too.
    for (std::size_t i = 0; i < s.size(); ++i) s.us[i] = -3.0 * s.mr[i] + 1.0;
    EXPECT_NEAR(lc2(s, 1, 0), 1.0, 1e-9);
}

namespace {

double mind(const MetricSamples& s) { return fusion::mindSscSimilarity(s, {}); }

}  // namespace

TEST(MindSsc, DescriptorsOfAStepEdgeFollowTheirDefinition) {
    // A 1D step along x on a 5x3 plane, distance 1, no patch (radius 0): at x = 2 (values 0 0 [0]
    // 9 9), the pair (+x, +y) compares I(3,y) = 9 with I(2,y+1) = 0: D = 81; the pairs not
    // involving +x compare equal values: D = 0. V = mean = (2 * 81) / 4 (the 4 pairs of the
    // four-neighbourhood: +x+y, +x-y, -x+y, -x-y). Descriptors exp(-D / V), normalised by the
    // largest (1): exp(-2) for the two +x pairs, 1 for the others.
    std::vector<double> v;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) v.push_back(x >= 3 ? 9.0 : 0.0);
    int channels = 0;
    fusion::MindOptions o;
    o.patchRadius = 0;
    const std::vector<float> d = fusion::mindSscDescriptors(v, std::vector<std::uint8_t>(15, 1), {5, 3, 1}, o, &channels);
    ASSERT_EQ(channels, 4);
    const float* at = &d[(1 * 5 + 2) * 4];
    // Pair order: (+x,+y), (+x,-y), (-x,+y), (-x,-y).
    EXPECT_NEAR(at[0], std::exp(-2.0), 1e-6);
    EXPECT_NEAR(at[1], std::exp(-2.0), 1e-6);
    EXPECT_NEAR(at[2], 1.0, 1e-6);
    EXPECT_NEAR(at[3], 1.0, 1e-6);
}

TEST(MindSsc, InvariantToContrastScaleAndInversionAndLowerForUnrelatedImages) {
    // Every sample counts here: masked samples are zero in both images' descriptors, which an
    // inverted contrast does not map onto zero.
    MetricSamples s = randomVolume({7, 6, 5}, 3);
    s.mask.assign(s.size(), 1);
    s.mr[5] = 50.0;
    s.us = s.mr;
    EXPECT_NEAR(mind(s), 1.0, 1e-6);
    for (std::size_t i = 0; i < s.size(); ++i) s.us[i] = 40.0 - 0.25 * s.us[i];  // inverted and scaled
    EXPECT_NEAR(mind(s), 1.0, 1e-5);
    const MetricSamples other = randomVolume({7, 6, 5}, 4);
    for (std::size_t i = 0; i < s.size(); ++i) s.us[i] = other.us[i];
    EXPECT_LT(mind(s), 0.9);
    // Nothing counts: 0.
    s.mask.assign(s.size(), 0);
    EXPECT_EQ(mind(s), 0.0);
}
