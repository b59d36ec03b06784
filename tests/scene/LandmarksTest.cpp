// Landmark registration: recovery of known rigid and similarity transforms from noisy points,
// FRE and TRE against values worked out by hand, per-phase registrations, degenerate input.
#include "fusion/Landmarks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace phasecast;
using namespace phasecast::fusion;

namespace {

double rotationErrorDegrees(const dmat4& truth, const dmat4& estimate) {
    const dmat3 rt = dmat3(truth) / std::cbrt(glm::determinant(dmat3(truth)));
    const dmat3 re = dmat3(estimate) / std::cbrt(glm::determinant(dmat3(estimate)));
    const dmat3 d = glm::transpose(rt) * re;
    // The angle from both its cosine (trace) and its sine (skew part): acos of the trace alone
    // cannot resolve angles below ~1e-6 degrees, where one rounding of the trace already lies.
    const double c = (d[0][0] + d[1][1] + d[2][2] - 1.0) / 2.0;
    const double s = 0.5 * glm::length(dvec3(d[1][2] - d[2][1], d[2][0] - d[0][2], d[0][1] - d[1][0]));
    return glm::degrees(std::atan2(s, c));
}

// The largest displacement between the two transforms over the given points, mm.
double maxDisplacementMm(const dmat4& truth, const dmat4& estimate, const std::vector<dvec3>& points) {
    double worst = 0.0;
    for (const dvec3& p : points)
        worst = std::max(worst, glm::length(transformPoint(truth, p) - transformPoint(estimate, p)));
    return worst;
}

dmat4 knownTransform() {
    dmat4 m = glm::translate(dmat4(1.0), dvec3(12.5, -7.25, 30.0));
    m = glm::rotate(m, glm::radians(23.0), glm::normalize(dvec3(0.3, -1.0, 0.5)));
    return m;
}

// Points spread over a cube of +-halfExtentMm around the origin.
LandmarkPairs noisyPairs(const dmat4& aFromB, int count, double sigma, std::uint32_t seed, double halfExtentMm = 50.0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> spread(-halfExtentMm, halfExtentMm);
    std::normal_distribution<double> noise(0.0, sigma);
    LandmarkPairs pairs;
    for (int i = 0; i < count; ++i) {
        const dvec3 b(spread(rng), spread(rng), spread(rng));
        const dvec3 a = transformPoint(aFromB, b);
        pairs.b.push_back(b + dvec3(noise(rng), noise(rng), noise(rng)));
        pairs.a.push_back(a + dvec3(noise(rng), noise(rng), noise(rng)));
    }
    return pairs;
}

// RMS over the points of the displacement between the two transforms, mm.
double rmsDisplacementMm(const dmat4& truth, const dmat4& estimate, const std::vector<dvec3>& points) {
    double sum2 = 0.0;
    for (const dvec3& p : points) {
        const dvec3 d = transformPoint(truth, p) - transformPoint(estimate, p);
        sum2 += glm::dot(d, d);
    }
    return std::sqrt(sum2 / double(points.size()));
}

}  // namespace

TEST(Landmarks, RecoversRigidTransformFromNoisyPoints) {
    // 12 landmarks over the MR field of view (+-80 mm), sigma 0.05 mm on every coordinate of both
    // sets. The rotation error falls like 1 / spread: with landmarks in +-50 mm, about 1 trial in
    // 20 exceeds 0.1 degrees; here none of 200 seeded trials may exceed 0.1 mm or 0.1 degrees.
    const dmat4 truth = knownTransform();
    for (std::uint32_t seed = 0; seed < 200; ++seed) {
        const LandmarkPairs pairs = noisyPairs(truth, 12, 0.05, seed, 80.0);
        const LandmarkFitResult fit = fitLandmarks(pairs);
        EXPECT_LT(rmsDisplacementMm(truth, fit.aFromB, pairs.b), 0.1) << "seed " << seed;
        EXPECT_LT(rotationErrorDegrees(truth, fit.aFromB), 0.1) << "seed " << seed;
        EXPECT_DOUBLE_EQ(fit.scale, 1.0);
        EXPECT_NEAR(glm::determinant(dmat3(fit.aFromB)), 1.0, 1e-12);  // a rotation, not a reflection
        // The least-squares fit explains the noisy points at least as well as the truth does.
        EXPECT_LE(fit.freMm, registrationErrorMm(truth, pairs) + 1e-12);
        // The residual is the noise: about sigma * sqrt(2 * 3) = 0.12 mm per pair, RMS.
        EXPECT_GT(fit.freMm, 0.03);
        EXPECT_LT(fit.freMm, 0.25);
    }
}

TEST(Landmarks, ExactPointsGiveExactTransformAndZeroFre) {
    const dmat4 truth = knownTransform();
    const LandmarkPairs pairs = noisyPairs(truth, 5, 0.0, 1);
    const LandmarkFitResult fit = fitLandmarks(pairs);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(fit.aFromB[c][r], truth[c][r], 1e-9);
    EXPECT_NEAR(fit.freMm, 0.0, 1e-9);
}

TEST(Landmarks, LargeRotationsIncludingHalfTurn) {
    for (double degrees : {90.0, 179.0, 180.0}) {
        const dmat4 truth = glm::rotate(dmat4(1.0), glm::radians(degrees), dvec3(0.0, 0.0, 1.0));
        const LandmarkFitResult fit = fitLandmarks(noisyPairs(truth, 8, 0.0, 5));
        EXPECT_LT(rotationErrorDegrees(truth, fit.aFromB), 1e-6) << degrees;
    }
}

TEST(Landmarks, SimilarityRecoversScale) {
    const dmat4 truth = glm::scale(knownTransform(), dvec3(1.3));
    const LandmarkPairs pairs = noisyPairs(truth, 12, 0.05, 9, 80.0);
    const LandmarkFitResult similar = fitLandmarks(pairs, LandmarkFit::Similarity);
    EXPECT_NEAR(similar.scale, 1.3, 1e-3);
    EXPECT_LT(rmsDisplacementMm(truth, similar.aFromB, pairs.b), 0.1);
    EXPECT_LT(rotationErrorDegrees(truth, similar.aFromB), 0.1);
    // A rigid fit cannot explain the 30 % scale: its FRE is many mm.
    EXPECT_GT(fitLandmarks(pairs).freMm, 5.0);
    EXPECT_LT(similar.freMm, 0.25);
}

TEST(Landmarks, FreOfSaddleConfigurationIsTheDisplacement) {
    // B: a square in z = 0; A: the corners moved +-d along z in a saddle. No rotation or shift
    // explains a saddle (it is orthogonal to every tilt), so the best fit is the identity and
    // every residual is d.
    const double d = 0.8;
    LandmarkPairs pairs;
    pairs.b = {{10, 10, 0}, {-10, -10, 0}, {10, -10, 0}, {-10, 10, 0}};
    pairs.a = {{10, 10, d}, {-10, -10, d}, {10, -10, -d}, {-10, 10, -d}};
    const LandmarkFitResult fit = fitLandmarks(pairs);
    EXPECT_NEAR(fit.freMm, d, 1e-9);
    for (double r : fit.residualsMm) EXPECT_NEAR(r, d, 1e-9);
    EXPECT_LT(maxDisplacementMm(dmat4(1.0), fit.aFromB, pairs.b), 1e-9);
}

TEST(Landmarks, TreOfHeldOutTargets) {
    // Targets displaced by (3, 0, 0) and (0, 4, 0) from where the transform puts them:
    // TRE = sqrt((9 + 16) / 2).
    const dmat4 aFromB = knownTransform();
    LandmarkPairs targets;
    targets.b = {{1, 2, 3}, {-20, 5, 7}};
    targets.a = {transformPoint(aFromB, targets.b[0]) + dvec3(3, 0, 0),
                 transformPoint(aFromB, targets.b[1]) + dvec3(0, 4, 0)};
    EXPECT_NEAR(registrationErrorMm(aFromB, targets), std::sqrt(12.5), 1e-12);

    // Fit on noisy fiducials, evaluate on exact held-out targets inside their spread: TRE small.
    const LandmarkFitResult fit = fitLandmarks(noisyPairs(aFromB, 12, 0.05, 77));
    const LandmarkPairs held = noisyPairs(aFromB, 6, 0.0, 78);
    EXPECT_LT(registrationErrorMm(fit.aFromB, held), 0.1);
}

TEST(Landmarks, RejectsDegenerateInput) {
    LandmarkPairs two{{{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}}};
    EXPECT_THROW(fitLandmarks(two), std::invalid_argument);
    LandmarkPairs collinear{{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}}, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}}};
    EXPECT_THROW(fitLandmarks(collinear), std::invalid_argument);
    LandmarkPairs unequal{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 0}, {1, 0, 0}}};
    EXPECT_THROW(fitLandmarks(unequal), std::invalid_argument);
}

TEST(Landmarks, PerPhaseAndPooledRegistrations) {
    const dmat4 t0 = knownTransform();
    const dmat4 t1 = glm::translate(dmat4(1.0), dvec3(0, 5, 0)) * knownTransform();
    // The same B points at both phases (same seed), so that the pooled fit is exactly known.
    std::vector<PhaseLandmarks> phases{{0.5, noisyPairs(t1, 6, 0.0, 2)}, {0.0, noisyPairs(t0, 6, 0.0, 2)}};
    const Registration perPhase = registrationFromLandmarks(phases);
    ASSERT_EQ(perPhase.phases.size(), 2u);
    EXPECT_EQ(perPhase.phases[0], 0.0);  // sorted
    EXPECT_LT(maxDisplacementMm(t0, perPhase.at(0.0), {{0, 0, 0}, {40, 40, 40}}), 1e-9);
    EXPECT_LT(maxDisplacementMm(t1, perPhase.at(0.5), {{0, 0, 0}, {40, 40, 40}}), 1e-9);

    const Registration pooled = registrationFromLandmarks(phases, LandmarkFit::Rigid, true);
    ASSERT_EQ(pooled.referenceFromModality.size(), 1u);
    // One transform for both: halfway between the two translations.
    const dvec3 mid = transformPoint(pooled.at(0.3), dvec3(0.0));
    EXPECT_NEAR(glm::length(mid - (transformPoint(t0, dvec3(0.0)) + dvec3(0, 2.5, 0))), 0.0, 1e-6);
}
