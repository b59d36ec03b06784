// Phase -> frame mapping for modalities of different frame counts.
#include "fusion/PhaseMapping.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phasecast::fusion;

namespace {
std::vector<double> even(int n) {
    std::vector<double> p(n);
    for (int k = 0; k < n; ++k) p[k] = double(k) / n;
    return p;
}
}  // namespace

TEST(PhaseMapping, NearestFrameForTwentyAndFortyThreeFrames) {
    const auto mr = even(20), echo = even(43);
    for (int i = 0; i < 1000; ++i) {
        const double phi = (i + 0.3) / 1000.0;  // off the exact half-way ties
        const auto expectedMr = std::size_t(std::llround(phi * 20)) % 20;
        const auto expectedEcho = std::size_t(std::llround(phi * 43)) % 43;
        EXPECT_EQ(nearestFrame(mr, phi), expectedMr) << phi;
        EXPECT_EQ(nearestFrame(echo, phi), expectedEcho) << phi;
    }
}

TEST(PhaseMapping, BlendWrapsAroundTheCycle) {
    const auto p = even(4);  // 0, .25, .5, .75
    FrameBlend b = blendFrames(p, 0.3);
    EXPECT_EQ(b.a, 1u);
    EXPECT_EQ(b.b, 2u);
    EXPECT_NEAR(b.weight, 0.2, 1e-12);
    b = blendFrames(p, 0.9);
    EXPECT_EQ(b.a, 3u);
    EXPECT_EQ(b.b, 0u);
    EXPECT_NEAR(b.weight, 0.6, 1e-12);
}

TEST(PhaseMapping, UnevenAndUnsortedPhases) {
    const std::vector<double> p = {0.5, 0.0, 0.1};
    EXPECT_EQ(nearestFrame(p, 0.04), 1u);
    EXPECT_EQ(nearestFrame(p, 0.97), 1u);
    const FrameBlend b = blendFrames(p, 0.3);
    EXPECT_EQ(b.a, 2u);
    EXPECT_EQ(b.b, 0u);
    EXPECT_NEAR(b.weight, 0.5, 1e-12);
}

TEST(PhaseMapping, SingleFrame) {
    EXPECT_EQ(nearestFrame({0.0}, 0.7), 0u);
    EXPECT_EQ(blendFrames({0.0}, 0.7).weight, 0.0);
}
