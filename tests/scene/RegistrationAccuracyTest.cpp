// Intensity registration recovers known poses: ultrasound simulated (with Rayleigh speckle)
// from each ACDC patient's end-diastolic MR on an oblique plane, registered back from seeded
// starts up to 10 mm and 10 degrees off. CI runs 10 seeded trials per patient (the target,
// >= 90 % within 1 mm and 1 degree); `phasecast register-bench` runs the full 50 per patient
// for docs/PERFORMANCE.md. Also: LC² recovers exactly on speckle-free planes of the source's own
// contrast, NMI on speckle-free echo-model planes, a start outside
// the capture range is not claimed to be recovered, and the per-phase driver warm-starts.
#include "support/TestData.h"

#include "fusion/Phantom.h"
#include "fusion/PhantomUltrasound.h"
#include "fusion/registration/PhaseRegistration.h"
#include "fusion/registration/SimulatedTrials.h"
#include "io/VolumeReader.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace phasecast;

namespace {

const char* const Patients[] = {"patient001", "patient002", "patient003", "patient005",
                                "patient007", "patient021", "patient030", "patient031"};

fusion::VolumeSequence readPatient(const std::string& name) {
    return io::readVolumeSequence(test::dataDir() / "mr-4d-acdc" / name / (name + "_4d.nii.gz"));
}

std::size_t edFrame(const fusion::VolumeSequence& mr) { return mr.endDiastoleFrame >= 0 ? std::size_t(mr.endDiastoleFrame) : 0; }

}  // namespace

TEST(RegistrationAccuracy, NmiRecoversSpeckledAcdcPlanesWithin1mmAnd1DegreeFrom10mm10Degrees) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    fusion::TrialOptions options;
    options.trials = 10;
    options.seed = 1;
    options.registration.metric = fusion::RegistrationMetric::Nmi;
    for (const char* name : Patients) {
        const fusion::VolumeSequence mr = readPatient(name);
        const auto results = fusion::runSimulatedTrials(mr, edFrame(mr), fusion::obliqueTrialPlane(mr, 96.0, 1.0, 1), options);
        int recovered = 0;
        double worstMm = 0.0, worstDegrees = 0.0, seconds = 0.0;
        for (const auto& r : results) {
            recovered += r.recovered;
            // The starts really are off by up to 10 mm / 10 degrees (RMS over the sector may
            // exceed 10 mm through the rotation).
            EXPECT_LE(r.startDegrees, 10.0 + 1e-9);
            if (r.recovered) worstMm = std::max(worstMm, r.errorMm), worstDegrees = std::max(worstDegrees, r.errorDegrees);
            seconds += r.seconds;
        }
        std::printf("[ REG      ] %s: %d/%zu within 1 mm and 1 deg (worst recovered %.3f mm, %.3f deg), %.3f s each\n", name,
                    recovered, results.size(), worstMm, worstDegrees, seconds / double(results.size()));
        EXPECT_GE(recovered, 9) << name;
    }
}

TEST(RegistrationAccuracy, Lc2RecoversSpeckleFreePlanesExactly) {
    // LC² models the ultrasound as a local linear function of the MR and its gradient
    // magnitude; the default echo model (dark blood, bright myocardium) is not one, and biases
    // LC²'s optimum by 0.1-0.2 mm / 0.25-0.5 degrees on these planes. The metric's exactness is
    // checked on planes that meet its model: the source's own contrast, without speckle.
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    fusion::TrialOptions options;
    options.trials = 4;
    options.seed = 11;
    options.toleranceMm = 0.1;
    options.toleranceDegrees = 0.1;
    options.registration.metric = fusion::RegistrationMetric::Lc2;
    for (const char* name : {"patient001", "patient030"}) {
        const fusion::VolumeSequence mr = readPatient(name);
        fusion::UltrasoundSimulation sim = fusion::obliqueTrialPlane(mr, 96.0, 1.0, 1);
        sim.speckle.enabled = false;
        sim.echo = fusion::EchoModel::sourceContrast();
        for (const auto& r : fusion::runSimulatedTrials(mr, edFrame(mr), sim, options))
            EXPECT_TRUE(r.recovered) << name << ": from " << r.startMm << " mm, " << r.startDegrees << " deg to " << r.errorMm
                                     << " mm, " << r.errorDegrees << " deg";
    }
}

TEST(RegistrationAccuracy, NmiRecoversSpeckleFreeEchoPlanesExactly) {
    // NMI needs only a functional relation between the images: through the non-monotonic echo
    // model (blood dark, myocardium bright) it still finds the true pose exactly without speckle.
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    fusion::TrialOptions options;
    options.trials = 4;
    options.seed = 11;
    options.toleranceMm = 0.1;
    options.toleranceDegrees = 0.1;
    options.registration.metric = fusion::RegistrationMetric::Nmi;
    for (const char* name : {"patient001", "patient030"}) {
        const fusion::VolumeSequence mr = readPatient(name);
        fusion::UltrasoundSimulation sim = fusion::obliqueTrialPlane(mr, 96.0, 1.0, 1);
        sim.speckle.enabled = false;
        for (const auto& r : fusion::runSimulatedTrials(mr, edFrame(mr), sim, options))
            EXPECT_TRUE(r.recovered) << name << ": from " << r.startMm << " mm, " << r.startDegrees << " deg to " << r.errorMm
                                     << " mm, " << r.errorDegrees << " deg";
    }
}

TEST(RegistrationAccuracy, FarStartsAreNotReportedAsRecovered) {
    // 35-40 mm off lies beyond the search bounds (20 mm per axis): the result cannot be the
    // truth, and the trial must say so rather than count it.
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    const fusion::VolumeSequence mr = readPatient("patient001");
    fusion::TrialOptions options;
    options.trials = 3;
    options.minMm = 35.0;
    options.maxMm = 40.0;
    options.maxDegrees = 0.0;
    for (const auto& r : fusion::runSimulatedTrials(mr, edFrame(mr), fusion::obliqueTrialPlane(mr), options)) {
        EXPECT_FALSE(r.recovered);
        EXPECT_GT(r.errorMm, 5.0);
    }
}

TEST(RegistrationAccuracy, EveryPhaseOfACineIsRecoveredStartingFromItsNeighbour) {
    // A plane cine simulated from every MR phase, shown 6 mm and 4 degrees off: the per-phase
    // driver registers each key to its own MR frame and hands each result on as the next start.
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient030/patient030_4d.nii.gz");
    auto mr = std::make_shared<fusion::VolumeSequence>(readPatient("patient030"));
    fusion::Scene scene;
    fusion::VolumeLayer mrLayer;
    mrLayer.sequence = mr;
    scene.volumes.push_back(mrLayer);
    const fusion::UltrasoundSimulation sim = fusion::obliqueTrialPlane(*mr, 96.0, 1.0, 3);
    fusion::PlaneLayer plane;
    plane.name = "echo";
    plane.images = std::make_shared<fusion::VolumeSequence>(fusion::simulatePlane(*mr, sim));
    scene.planes.push_back(plane);
    const dvec3 centre = sim.pose.pixelCentre(sim.pose.size.x / 2, sim.pose.size.y / 2);
    fusion::TrialOptions offset;
    offset.minMm = offset.maxMm = 6.0;
    offset.minDegrees = offset.maxDegrees = 4.0;
    const dmat4 start = fusion::randomRigidOffset(5, centre, offset);
    const auto layer = fusion::findMovingLayer(scene, "echo");
    ASSERT_TRUE(layer);
    // Every third phase keeps the test short; the neighbour of each is the previous one done.
    std::vector<std::size_t> keys;
    for (std::size_t k = 0; k < mr->frameCount(); k += 3) keys.push_back(k);
    std::vector<dmat4> starts;
    const fusion::LayerRegistration result = fusion::registerLayer(
        scene, *layer, keys, start, {}, [&](std::size_t, std::size_t, const fusion::PhaseResult& r) { starts.push_back(r.start); });
    ASSERT_EQ(result.results.size(), keys.size());
    ASSERT_EQ(result.registration.referenceFromModality.size(), mr->frameCount());
    const fusion::MovingFrame frame0 = fusion::movingFrameOf(scene, *layer, result.results[0].key);
    const fusion::MovingGrid grid = fusion::movingGrid(*frame0.images, 0, frame0.modalityFromIndex, frame0.sector, 4);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const fusion::PhaseResult& r = result.results[i];
        EXPECT_EQ(r.key.referenceFrame, keys[i]);
        const fusion::PoseDifference e = fusion::poseDifference(r.fit.referenceFromModality, dmat4(1.0), grid.points);
        EXPECT_LT(e.rmsMm, 1.0) << "key " << keys[i];
        EXPECT_LT(e.degrees, 1.0) << "key " << keys[i];
        EXPECT_GT(r.fit.metricAfter, r.fit.metricBefore);
        // The first starts from the given pose, the others from the previous result.
        const dmat4 expected = i == 0 ? start : result.results[i - 1].fit.referenceFromModality;
        EXPECT_LT(fusion::poseDifference(r.start, expected, grid.points).rmsMm, 1e-9);
        // Unregistered keys keep the layer's current (identity) pose; registered ones the result.
        EXPECT_EQ(result.registration.referenceFromModality[keys[i]], r.fit.referenceFromModality);
    }
    EXPECT_EQ(result.registration.referenceFromModality[1], dmat4(1.0));
}

TEST(RegistrationAccuracy, A3dUltrasoundVolumeReturnsToItsKnownProbePose) {
    // The phantom's 3D ultrasound (40^3 at 3 mm, speckled, in a probe frame whose pose per phase
    // is known) shown 4 mm and 4 degrees off at phase 0: the registration brings it back onto
    // the phantom MR (64^3 at 2.5 mm) within 1 mm and 1 degree over the scanned cone.
    fusion::PhantomOptions mrOptions;
    auto mr = std::make_shared<fusion::VolumeSequence>(fusion::makeHeartPhantom(mrOptions));
    fusion::SimulatedUltrasoundVolume us = fusion::simulatePhantomVolume();
    const dmat4 truth = us.registration.at(us.sequence.framePhases[0]);
    fusion::Scene scene;
    fusion::VolumeLayer mrLayer;
    mrLayer.sequence = mr;
    scene.volumes.push_back(mrLayer);
    fusion::VolumeLayer usLayer;
    usLayer.name = "us3d";
    usLayer.sequence = std::make_shared<fusion::VolumeSequence>(std::move(us.sequence));
    scene.volumes.push_back(usLayer);
    const auto layer = fusion::findMovingLayer(scene, "us3d");
    ASSERT_TRUE(layer);
    ASSERT_FALSE(layer->plane);
    const fusion::PhaseKey key = fusion::registrationKeys(scene, *layer).at(0);
    const fusion::MovingFrame frame = fusion::movingFrameOf(scene, *layer, key);
    const fusion::MovingGrid cone = fusion::movingGrid(*frame.images, 0, frame.modalityFromIndex, frame.sector, 2);
    std::vector<dvec3> points;
    dvec3 centre(0.0);
    for (std::size_t i = 0; i < cone.points.size(); ++i)
        if (cone.mask[i]) points.push_back(cone.points[i]), centre += cone.points[i];
    centre = transformPoint(truth, centre / double(points.size()));
    fusion::TrialOptions offset;
    offset.minMm = offset.maxMm = 4.0;
    offset.minDegrees = offset.maxDegrees = 4.0;
    const dmat4 start = fusion::randomRigidOffset(21, centre, offset) * truth;
    const fusion::LayerRegistration r = fusion::registerLayer(scene, *layer, {0}, start, {});
    ASSERT_EQ(r.results.size(), 1u);
    const fusion::PoseDifference before = fusion::poseDifference(start, truth, points);
    const fusion::PoseDifference after = fusion::poseDifference(r.results[0].fit.referenceFromModality, truth, points);
    std::printf("[ REG 3D   ] from %.2f mm %.2f deg to %.3f mm %.3f deg in %.2f s\n", before.rmsMm, before.degrees, after.rmsMm,
                after.degrees, r.results[0].fit.seconds);
    EXPECT_GT(before.rmsMm, 3.0);
    EXPECT_LT(after.rmsMm, 1.0);
    EXPECT_LT(after.degrees, 1.0);
}
