// Measurements (fusion/Measurements.h, MeasurementViews.h): angle and distance values on known
// geometry; per-phase sets kept sorted and refused where malformed; and a known dimension of
// the phantom measured on its data as a reader would: the LV cavity's diameter along its short
// axis (fusion/Phantom.cpp: an inner radius of 20 mm at ED, 20 x (1 - 0.32) = 13.6 mm at ES)
// between the edge pixels of an axial slice view, found in the data the view shows, and its
// radius from the slice's centre pixel to the first opaque hit of a 3D view's ray.
#include "fusion/DefaultScene.h"
#include "fusion/MeasurementPhaseTable.h"
#include "fusion/MeasurementViews.h"
#include "fusion/Phantom.h"
#include "fusion/SimulatedUltrasound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace phasecast;
using namespace phasecast::fusion;

TEST(Measurements, AnglesAndDistancesOfKnownGeometry) {
    EXPECT_DOUBLE_EQ(distanceMm({1, 2, 3}, {4, 6, 3}), 5.0);
    const dvec3 o(10, -5, 2);
    EXPECT_NEAR(angleDegrees(o + dvec3(3, 0, 0), o, o + dvec3(0, 0, 7)), 90.0, 1e-12);
    EXPECT_NEAR(angleDegrees(o + dvec3(1, 0, 0), o, o + dvec3(2, 2, 0)), 45.0, 1e-12);
    EXPECT_NEAR(angleDegrees(o + dvec3(1, 0, 0), o, o + dvec3(-4, 0, 0)), 180.0, 1e-12);
    EXPECT_NEAR(angleDegrees(o + dvec3(1, 0, 0), o, o + dvec3(-1, std::sqrt(3.0), 0)), 120.0, 1e-12);
    // Near 0 degrees the atan2 form keeps its accuracy (acos of a cosine near 1 would not).
    EXPECT_NEAR(angleDegrees(o + dvec3(1, 0, 0), o, o + dvec3(1, 1e-7, 0)), glm::degrees(1e-7), 1e-12);
    EXPECT_THROW(angleDegrees(o, o, o + dvec3(1, 0, 0)), std::invalid_argument);

    const Measurement angle{"RV-LV", MeasurementKind::Angle, false, {{0.0, {{0, 10, 0}, {0, 0, 0}, {10, 10, 0}}}}};
    EXPECT_NEAR(measurementValue(angle.kind, angle.sets[0]), 45.0, 1e-12);
    EXPECT_EQ(measurementLabel(angle, 45.04), "RV-LV 45.0\xC2\xB0");
    EXPECT_EQ(measurementLabel({"LV", MeasurementKind::Distance, false, {}}, 48.25), "LV 48.2 mm");
}

TEST(Measurements, PerPhaseSetsStaySortedAndMalformedOnesAreRefused) {
    Measurement m{"LV", MeasurementKind::Distance, true, {}};
    setPointsAtPhase(m, 0.35, {{0, 0, 0}, {0, 27, 0}});
    setPointsAtPhase(m, 0.0, {{0, 0, 0}, {0, 40, 0}});
    setPointsAtPhase(m, 0.35, {{0, 0, 0}, {0, 28, 0}});  // replaces its phase's set
    ASSERT_EQ(m.sets.size(), 2u);
    EXPECT_NO_THROW(validateMeasurement(m));
    const std::vector<MeasurementRow> table = measurementTable(m);
    ASSERT_EQ(table.size(), 2u);
    EXPECT_EQ(table[0].phase, 0.0);
    EXPECT_DOUBLE_EQ(table[0].value, 40.0);
    EXPECT_EQ(table[1].phase, 0.35);
    EXPECT_DOUBLE_EQ(table[1].value, 28.0);
    EXPECT_EQ(pointsAtPhase(m, 0.35), &m.sets[1]);
    EXPECT_EQ(pointsAtPhase(m, 0.5), nullptr) << "not placed on that frame: not shown";
    Measurement all{"LV", MeasurementKind::Distance, false, {{0.0, {{0, 0, 0}, {1, 0, 0}}}}};
    EXPECT_EQ(pointsAtPhase(all, 0.77), &all.sets[0]);

    Measurement bad = m;
    std::swap(bad.sets[0], bad.sets[1]);
    EXPECT_THROW(validateMeasurement(bad), std::invalid_argument) << "unsorted";
    bad = m;
    bad.sets[1].phase = 1.0;
    EXPECT_THROW(validateMeasurement(bad), std::invalid_argument) << "phase 1";
    bad = m;
    bad.sets[0].points.pop_back();
    EXPECT_THROW(validateMeasurement(bad), std::invalid_argument) << "one point";
    bad = m;
    bad.sets[0].points[0].x = std::nan("");
    EXPECT_THROW(validateMeasurement(bad), std::invalid_argument) << "NaN";
    bad = m;
    bad.perPhase = false;
    EXPECT_THROW(validateMeasurement(bad), std::invalid_argument) << "two sets for all phases";
    EXPECT_THROW(validateMeasurement({"", MeasurementKind::Distance, false, all.sets}), std::invalid_argument) << "no name";
    EXPECT_THROW(validateMeasurement({"A", MeasurementKind::Angle, false, {{0.0, {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}}}}),
                 std::invalid_argument) << "an angle without direction";
}

namespace {

// The phantom's LV: centre and the direction of its short axis that lies in the axial plane
// (Phantom.cpp: heartAxes() = Rz(35 deg) Rx(-25 deg), whose first column Rx leaves alone).
const dvec3 LvCentre(8.0, 0.0, 0.0);
const dvec3 ShortAxis(std::cos(glm::radians(35.0)), std::sin(glm::radians(35.0)), 0.0);
// Blood 0.95, myocardium 0.45 of 40000 (Phantom.cpp): the cavity's edge is where the data
// crosses half way.
constexpr double EdgeValue = 0.70 * 40000.0;

// Built once for both tests.
const Scene& phantomScene() {
    static const Scene scene = [] {
        PhantomOptions o;
        o.size = 64;    // 2.5 mm voxels
        o.phases = 20;  // ES (phase 0.35) is frame 7
        return sceneForVolume(std::make_shared<VolumeSequence>(makeHeartPhantom(o)), "phantom");
    }();
    return scene;
}

// The pixel of the slice view where the data it shows, walked from `from` along `direction`
// (pixels) at a twentieth of a pixel, first falls below the cavity's edge value.
dvec2 edgePixel(const Scene& scene, const SceneFrame& frame, const SliceGeometry& g, std::size_t frameIndex, dvec2 from, dvec2 direction) {
    const TrilinearSampler sample(*scene.volumes[0].sequence);
    for (double t = 0.0; t < 2000.0; t += 0.05) {
        const dvec2 p = from + t * direction;
        if (sample(frameIndex, g.worldAt(p), 0.0) < EdgeValue) return p;
    }
    ADD_FAILURE() << "no edge";
    return from;
}

}  // namespace

TEST(Measurements, TheLvDiameterOfThePhantomPickedOnAnAxialSliceAtEdAndEs) {
    const Scene& scene = phantomScene();
    const ViewState axial{*ViewSpec::parse("axial")};
    const ivec2 size{512, 512};
    const struct { double phase; std::size_t frame; double diameterMm; } phases[] = {{0.0, 0, 40.0}, {PhantomEndSystole, 7, 40.0 * 0.68}};
    Measurement lv{"LV", MeasurementKind::Distance, true, {}};
    for (const auto& ph : phases) {
        const SceneFrame frame = frameAt(scene, ph.phase);
        const SliceGeometry g = sliceGeometry(scene, frame, axial, {LvCentre}, size);
        ASSERT_LT(std::abs(g.distance(LvCentre)), 1e-9) << "the slice passes through the LV centre";
        const dvec2 centre = g.pixelAt(LvCentre);
        const dvec2 along = glm::normalize(g.pixelAt(LvCentre + ShortAxis) - centre);
        // The two edge pixels a reader would click, found in the picture's data.
        const dvec2 a = edgePixel(scene, frame, g, ph.frame, centre, -along), b = edgePixel(scene, frame, g, ph.frame, centre, along);
        const auto pa = pointOnData(scene, frame, scene.camera, g, size, a), pb = pointOnData(scene, frame, scene.camera, g, size, b);
        ASSERT_TRUE(pa && pb);
        setPointsAtPhase(lv, shownReferencePhase(scene, frame), {*pa, *pb});
        // Tolerance: the edge of a 2.5 mm grid, blurred over about 2 mm and trilinearly sampled
        // with 2 % noise, is found to a quarter millimetre at each end (measured: 40.02 and
        // 27.04 mm); one pixel is 0.3 mm.
        EXPECT_NEAR(distanceMm(*pa, *pb), ph.diameterMm, 0.5) << "phase " << ph.phase << " mm/pixel " << g.mmPerPixel;
        std::printf("phantom LV diameter at phase %.2f: %.3f mm (truth %.1f)\n", ph.phase, distanceMm(*pa, *pb), ph.diameterMm);
    }
    ASSERT_NO_THROW(validateMeasurement(lv));
    const auto table = measurementTable(lv);
    ASSERT_EQ(table.size(), 2u);
    EXPECT_NEAR(table[0].value - table[1].value, 40.0 * 0.32, 1.5) << "the shortening from ED to ES";
}

TEST(Measurements, TheLvRadiusOfThePhantomFromASlicePickToA3dRayPick) {
    Scene scene = phantomScene();
    // Only the blood pool is opaque: the 3D ray's first hit is the cavity's edge.
    TransferFunction blood;
    blood.points = {{0.0, {0, 0, 0, 0}}, {EdgeValue - 1.0, {0, 0, 0, 0}}, {EdgeValue + 1.0, {1, 1, 1, 1}}, {40000.0, {1, 1, 1, 1}}};
    scene.volumes[0].transferFunction = blood;
    Camera camera;
    camera.eye = LvCentre + 300.0 * ShortAxis;
    camera.target = LvCentre;
    camera.up = {0, 0, 1};
    const ivec2 size{101, 101};
    for (const double phase : {0.0, PhantomEndSystole}) {
        const SceneFrame frame = frameAt(scene, phase);
        const SliceGeometry g = sliceGeometry(scene, frame, {*ViewSpec::parse("axial")}, {LvCentre}, {256, 256});
        const auto centre = pointOnData(scene, frame, camera, g, g.size, g.pixelAt(LvCentre));
        const auto edge = pointOnData(scene, frame, camera, std::nullopt, size, dvec2(50.5));  // the picture's centre
        ASSERT_TRUE(centre && edge);
        const double radius = phase == 0.0 ? 20.0 : 20.0 * 0.68;
        // Within a ray step (half a 2.5 mm voxel) and the edge's sampling (0.6 mm).
        EXPECT_NEAR(distanceMm(*centre, *edge), radius, 1.0) << "phase " << phase;
        EXPECT_NEAR(glm::length(glm::cross(*edge - LvCentre, ShortAxis)), 0.0, 1e-6) << "on the ray through the picture's centre";
    }
    // A ray that meets nothing opaque measures nothing.
    camera.target = camera.eye + dvec3(0, 0, 1);
    EXPECT_FALSE(pointOnData(scene, frameAt(scene, 0.0), camera, std::nullopt, size, dvec2(50.5)));
}

// The table per phase (fusion/MeasurementPhaseTable.h): one row per MR frame, a per-phase
// distance valued only on the frames it was placed on, one for all phases on every frame, the
// rows of ED and ES marked where the user set them, and the change from ED to ES.
TEST(Measurements, TheTablePerPhaseHasEveryFrameWithEdAndEsMarked) {
    Scene scene = phantomScene();  // 20 frames
    const std::vector<double>& phases = scene.volumes[0].sequence->framePhases;
    Measurement lv{"LV", MeasurementKind::Distance, true, {}};
    setPointsAtPhase(lv, phases[0], {{0, 0, 0}, {0, 40, 0}});
    setPointsAtPhase(lv, phases[7], {{0, 0, 0}, {0, 27, 0}});
    scene.measurements = {lv, {"axis", MeasurementKind::Angle, false, {{0.0, {{10, 0, 0}, {0, 0, 0}, {0, 10, 0}}}}}};
    scene.playback.endDiastolePhase = phases[0];
    scene.playback.endSystolePhase = phases[7];
    const MeasurementPhaseTable table = measurementPhaseTable(scene);
    ASSERT_EQ(table.names, (std::vector<std::string>{"LV", "axis"}));
    ASSERT_EQ(table.rows.size(), 20u);
    for (std::size_t k = 0; k < 20; ++k) {
        const MeasurementPhaseRow& row = table.rows[k];
        EXPECT_EQ(row.frame, k);
        EXPECT_EQ(row.phase, phases[k]);
        EXPECT_EQ(row.event, k == 0 ? CardiacEvent::EndDiastole : k == 7 ? CardiacEvent::EndSystole : CardiacEvent::None) << k;
        ASSERT_EQ(row.values.size(), 2u);
        if (k == 0 || k == 7) EXPECT_DOUBLE_EQ(*row.values[0], k == 0 ? 40.0 : 27.0);
        else EXPECT_FALSE(row.values[0]) << "LV was not placed on frame " << k;
        EXPECT_NEAR(*row.values[1], 90.0, 1e-12) << "an angle for all phases has its value on every frame";
    }
    EXPECT_DOUBLE_EQ(*endDiastoleToEndSystole(table, 0), -13.0);
    EXPECT_DOUBLE_EQ(*endDiastoleToEndSystole(table, 1), 0.0);
    scene.playback.endSystolePhase = phases[9];  // LV not measured at that ES
    EXPECT_FALSE(endDiastoleToEndSystole(measurementPhaseTable(scene), 0));
}
