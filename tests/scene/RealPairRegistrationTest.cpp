// Registration on the one real MR-US pair (RESECT case 24: a T1 MR and an intra-operative 3D
// ultrasound of one brain, on one grid, aligned by tracking to about 1 mm; the tracked pose is
// the identity): from a fixed start 6 mm and 6 degrees off, the default real-ultrasound
// registration (MIND-SSC) comes back within 2 mm RMS (over the ultrasound's non-zero voxels) of
// the tracked pose, and its verdict is good. The target is 1 mm: MIND-SSC's optimum on
// this pair lies 1.2-1.7 mm from the tracked pose (docs/PERFORMANCE.md), so 2 mm is what the
// code holds today, and the test keeps it from getting worse. The full measurement (50 starts, 20 planes) is
// `phasecast register-bench --resect`, in docs/PERFORMANCE.md. Also, without data: the per-key
// driver neither applies a poor key nor lets it seed the next.
#include "support/TestData.h"

#include "fusion/Phantom.h"
#include "fusion/registration/PhaseRegistration.h"
#include "fusion/registration/RealPairTrials.h"
#include "fusion/registration/SimulatedTrials.h"
#include "io/VolumeReader.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace phasecast;

TEST(RealPairRegistration, Case24ReturnsToItsTrackedPoseFrom6mmAnd6Degrees) {
    PHASECAST_REQUIRE_DATA("mr-us-brain-resect/Case24-US.nii.gz");
    const auto dir = test::dataDir() / "mr-us-brain-resect";
    const fusion::VolumeSequence mr = io::readVolumeSequence(dir / "Case24-T1.nii.gz");
    const fusion::VolumeSequence us = io::readVolumeSequence(dir / "Case24-US.nii.gz");
    const fusion::IntensityRegistrationOptions o = fusion::realUltrasoundOptions(fusion::RegistrationMetric::Mind, 0.5, true);
    const fusion::FixedVolume fixed(mr, 0, fusion::metricNeedsGradient(o.metric));
    const fusion::MovingFrame volume = fusion::ultrasoundVolumeFrame(us);
    const std::vector<dvec3> support = fusion::supportPoints(volume, 2);
    const auto [lo, hi] = us.geometry.worldBounds();
    fusion::TrialOptions offset;
    offset.minMm = offset.maxMm = 6.0;
    offset.minDegrees = offset.maxDegrees = 6.0;
    const dmat4 start = fusion::randomRigidOffset(24, 0.5 * (lo + hi), offset);
    const fusion::IntensityRegistrationResult r = fusion::registerFrame(fixed, volume, start, o);
    const double before = fusion::poseDifference(start, dmat4(1.0), support).rmsMm;
    const double after = fusion::poseDifference(r.referenceFromModality, dmat4(1.0), support).rmsMm;
    std::printf("[ REAL     ] case 24 (%s): %.2f mm RMS off -> %.3f mm, metric %.4f -> %.4f, %.2f s (%.2f s CPU), %d evaluations, %s\n",
                fusion::registrationMetricName(o.metric), before, after, r.metricBefore, r.metricAfter, r.seconds, r.cpuSeconds, r.evaluations,
                r.verdict.summary(r.translationMm, r.rotationDegrees, o.verdict).c_str());
    EXPECT_GT(before, 5.0);
    EXPECT_LT(after, 2.0);
    EXPECT_GT(r.metricAfter, r.metricBefore);
    EXPECT_FALSE(r.verdict.poor());
}

namespace {

// A phantom MR of three phases and a plane cine simulated from it at a known oblique pose, whose
// frame 1 shows the anatomy 10 mm along the plane's columns (as if the probe had slipped): its
// registration must move about 10 mm.
struct SlippedCine {
    fusion::Scene scene;
    fusion::UltrasoundSimulation sim;
};

SlippedCine slippedCine() {
    SlippedCine c;
    fusion::PhantomOptions p;
    p.size = 48;
    p.phases = 3;
    auto mr = std::make_shared<fusion::VolumeSequence>(fusion::makeHeartPhantom(p));
    fusion::VolumeLayer mrLayer;
    mrLayer.sequence = mr;
    c.scene.volumes.push_back(mrLayer);
    c.sim = fusion::obliqueTrialPlane(*mr, 80.0, 1.0, 3);
    fusion::VolumeSequence frames = fusion::simulatePlane(*mr, c.sim);
    fusion::UltrasoundSimulation slipped = c.sim;
    slipped.pose = c.sim.pose.translated(c.sim.pose.uAxis * 10.0);
    frames.frames[1] = fusion::simulatePlane(*mr, slipped).frames[1];
    fusion::PlaneLayer plane;
    plane.name = "echo";
    plane.images = std::make_shared<fusion::VolumeSequence>(std::move(frames));
    c.scene.planes.push_back(plane);
    return c;
}

}  // namespace

TEST(RegistrationVerdict, APoorKeyIsNotAppliedUnlessAcceptedAndNeverSeedsTheNext) {
    const SlippedCine c = slippedCine();
    const auto layer = fusion::findMovingLayer(c.scene, "echo");
    ASSERT_TRUE(layer);
    fusion::TrialOptions offset;
    offset.minMm = offset.maxMm = 3.0;
    offset.minDegrees = offset.maxDegrees = 2.0;
    const dvec3 centre = c.sim.pose.pixelCentre(c.sim.pose.size.x / 2, c.sim.pose.size.y / 2);
    const dmat4 start = fusion::randomRigidOffset(5, centre, offset);
    fusion::IntensityRegistrationOptions o;
    o.verdict.captureMm = 6.0;  // key 0 moves about 3 mm, the slipped key 1 about 10 mm
    std::vector<dvec3> fan;
    for (int y = 0; y < c.sim.pose.size.y; y += 8)
        for (int x = 0; x < c.sim.pose.size.x; x += 8) fan.push_back(c.sim.pose.pixelCentre(x, y));
    for (const bool accept : {false, true}) {
        fusion::LayerPolicy policy;
        policy.acceptPoor = accept;
        const fusion::LayerRegistration r = fusion::registerLayer(c.scene, *layer, {}, start, o, {}, policy);
        ASSERT_EQ(r.results.size(), 3u);
        const fusion::PhaseResult &k0 = r.results[0], &k1 = r.results[1], &k2 = r.results[2];
        EXPECT_FALSE(k0.fit.verdict.poor()) << k0.fit.verdict.summary(k0.fit.translationMm, k0.fit.rotationDegrees, o.verdict);
        EXPECT_TRUE(k1.fit.verdict.poor());
        EXPECT_TRUE(k1.fit.verdict.beyondCaptureRange) << "moved " << k1.fit.translationMm << " mm";
        EXPECT_NE(k1.fit.verdict.summary(k1.fit.translationMm, k1.fit.rotationDegrees, o.verdict).find("capture range"),
                  std::string::npos);
        EXPECT_LT(fusion::poseDifference(k0.fit.referenceFromModality, dmat4(1.0), fan).rmsMm, 1.0);
        // Key 1 started from key 0's good result, key 2 from key 0's too, not from key 1's.
        EXPECT_LT(fusion::poseDifference(k1.start, k0.fit.referenceFromModality, fan).rmsMm, 1e-9);
        EXPECT_LT(fusion::poseDifference(k2.start, k0.fit.referenceFromModality, fan).rmsMm, 1e-9);
        EXPECT_FALSE(k2.fit.verdict.poor());
        // Applied: key 1 only when accepted; else it keeps the layer's current pose (identity).
        EXPECT_TRUE(k0.applied);
        EXPECT_EQ(k1.applied, accept);
        EXPECT_EQ(r.registration.referenceFromModality[1], accept ? k1.fit.referenceFromModality : dmat4(1.0));
        EXPECT_EQ(r.registration.referenceFromModality[2], k2.fit.referenceFromModality);
    }
}
