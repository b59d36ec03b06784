// NMI and LC² against values worked out by hand on tiny images (the working is in the
// comments), and their masking: samples outside the sector or outside the MR do not count.
#include "fusion/registration/SimilarityMetrics.h"

#include <gtest/gtest.h>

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

double lc2(const MetricSamples& s, int radius, int minSamples) {
    fusion::Lc2Options o;
    o.patchRadius = radius;
    o.minPatchSamples = minSamples;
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
    // Two slices of a 3D grid: patches are 2D, so the second slice's values do not mix in.
    MetricSamples v = samples({2, 2, 2}, {1, 2, 3, 4, 1, 2, 3, 4}, {1, 1, 2, 2, 4, 3, 2, 1});
    // Slice 1 has US = 5 - MR exactly (explained fully, same variance 5/4 per patch):
    // (4 * 5/4 * 0.8 + 4 * 5/4 * 1) / (8 * 5/4) = 0.9.
    EXPECT_NEAR(lc2(v, 1, 2), 0.9, 1e-12);
}

TEST(Lc2, ConstantUltrasoundCarriesNoWeight) {
    EXPECT_EQ(lc2(samples({2, 2, 1}, {3, 3, 3, 3}, {1, 2, 3, 4}), 1, 2), 0.0);
}
