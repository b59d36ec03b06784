// Cardiac phases from frame times and trigger times (io/CardiacTiming.h), natural file order
// (io/NaturalOrder.h) and slice stacking (io/dicom/SliceStack.h): pure functions, no files.
#include "io/CardiacTiming.h"
#include "io/InputError.h"
#include "io/NaturalOrder.h"
#include "io/dicom/SliceStack.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace phasecast;
using namespace phasecast::io;

TEST(CardiacTiming, CineWithoutHeartRateIsOneCycle) {
    const auto phases = cinePhases(evenFrameStarts(16, 69.47), 0.0);
    ASSERT_EQ(phases.size(), 16u);
    for (int k = 0; k < 16; ++k) EXPECT_NEAR(phases[k], k / 16.0, 1e-12);
}

TEST(CardiacTiming, CineLongerThanOneBeatWrapsWithHeartRate) {
    // 75 bpm: R-R 800 ms; 20 frames of 100 ms cover 2.5 beats.
    const auto phases = cinePhases(evenFrameStarts(20, 100.0), 75.0);
    EXPECT_NEAR(phases[0], 0.0, 1e-12);
    EXPECT_NEAR(phases[4], 0.5, 1e-12);
    EXPECT_NEAR(phases[8], 0.0, 1e-12);  // 800 ms: the next beat
    EXPECT_NEAR(phases[9], 0.125, 1e-12);
    for (double p : phases) EXPECT_TRUE(p >= 0.0 && p < 1.0);
}

TEST(CardiacTiming, CineShorterThanOneBeatCoversPartOfTheCycle) {
    const auto phases = cinePhases(evenFrameStarts(4, 100.0), 60.0);  // R-R 1000 ms
    EXPECT_NEAR(phases[3], 0.3, 1e-12);
}

TEST(CardiacTiming, FrameTimeVectorGivesUnevenStarts) {
    const auto starts = frameStartsFromVector({0.0, 30.0, 40.0, 30.0});
    EXPECT_EQ(starts, (std::vector<double>{0.0, 30.0, 70.0, 100.0}));
    const auto phases = cinePhases(starts, 0.0);  // one cycle of 100 + 100/3 ms
    EXPECT_NEAR(phases[2], 70.0 / (100.0 + 100.0 / 3.0), 1e-12);
}

TEST(CardiacTiming, RrIntervalPrefersNominalThenHeartRateThenSpread) {
    const std::vector<double> triggers{20, 70, 120, 170};
    EXPECT_DOUBLE_EQ(rrIntervalMs(triggers, 900.0, 75.0), 900.0);
    EXPECT_DOUBLE_EQ(rrIntervalMs(triggers, 0.0, 75.0), 800.0);
    EXPECT_DOUBLE_EQ(rrIntervalMs(triggers, 0.0, 0.0), 220.0);  // last + mean step
    EXPECT_DOUBLE_EQ(rrIntervalMs({100.0}, 0.0, 0.0), 0.0);
    const auto phases = triggerPhases({0.0, 450.0, 900.0, 1000.0}, 900.0);
    EXPECT_NEAR(phases[1], 0.5, 1e-12);
    EXPECT_NEAR(phases[2], 0.0, 1e-12);  // a trigger at the R-R wraps to the next beat's start
    EXPECT_NEAR(phases[3], 100.0 / 900.0, 1e-12);
}

TEST(NaturalOrder, NumbersCompareByValue) {
    std::vector<std::string> names{"f10.png", "f2.png", "F1.png", "f02.png", "f1b.png", "g.png", "f100.png"};
    std::sort(names.begin(), names.end(), [](const auto& a, const auto& b) { return naturalLess(a, b); });
    EXPECT_EQ(names, (std::vector<std::string>{"F1.png", "f1b.png", "f2.png", "f02.png", "f10.png", "f100.png", "g.png"}));
    EXPECT_FALSE(naturalLess("a", "a"));
}

namespace {
SlicePlane obliquePlane() {
    SlicePlane plane;
    const double c = std::cos(0.3), s = std::sin(0.3);
    plane.rowDirection = dvec3(c, s, 0.0);
    plane.columnDirection = dvec3(0.0, 0.0, -1.0);
    plane.pixelSpacing = dvec2(0.7, 0.8);
    plane.columns = 8;
    plane.rows = 6;
    return plane;
}
}  // namespace

TEST(SliceStack, SortsAlongTheNormalAndTakesThePitchFromPositions) {
    const SlicePlane plane = obliquePlane();
    const dvec3 normal = sliceNormal(plane, "x");
    const dvec3 p0(10.0, -5.0, 3.0);
    // Given out of order; Slice Thickness (5) differs from the true pitch (2.5).
    const std::vector<dvec3> positions{p0 + 2.5 * 2 * normal, p0, p0 + 2.5 * 3 * normal, p0 + 2.5 * normal};
    const SliceStack stack = stackSlices(positions, plane, 5.0, "x");
    EXPECT_EQ(stack.order, (std::vector<std::size_t>{1, 3, 0, 2}));
    EXPECT_NEAR(stack.geometry.spacing.z, 2.5, 1e-12);
    EXPECT_EQ(stack.geometry.dims, ivec3(8, 6, 4));
    const dvec3 world = transformPoint(stack.geometry.worldFromIndex(), dvec3(3, 2, 1));
    const dvec3 expected = p0 + 3 * 0.7 * plane.rowDirection + 2 * 0.8 * plane.columnDirection + 2.5 * normal;
    EXPECT_LT(glm::length(world - expected), 1e-9);
}

TEST(SliceStack, RefusesAMissingSliceAndDuplicates) {
    const SlicePlane plane = obliquePlane();
    const dvec3 n = sliceNormal(plane, "x");
    try {
        stackSlices({dvec3(0.0), 2.0 * n, 6.0 * n}, plane, 0.0, "stack");
        FAIL() << "a gap in the stack was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "(0020,0032) Image Position (Patient)");
    }
    EXPECT_THROW(stackSlices({dvec3(0.0), dvec3(0.0)}, plane, 0.0, "stack"), InputError);
    SlicePlane skew = plane;
    skew.columnDirection = glm::normalize(plane.rowDirection + dvec3(0, 0, 1));
    EXPECT_THROW(sliceNormal(skew, "x"), InputError);
}
