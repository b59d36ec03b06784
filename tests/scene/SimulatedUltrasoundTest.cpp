// Simulated ultrasound against its ground truth: a plane cut from the MR phantom matches the
// analytic phantom at the same points and not 5 mm off; the fan mask is exact; the geometry puts
// every pixel on the plane; speckle is seeded; the 3D sequence lines up only when registered.
#include "fusion/Phantom.h"
#include "fusion/PhantomUltrasound.h"
#include "fusion/SimulatedUltrasound.h"
#include "fusion/Speckle.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phasecast;
using namespace phasecast::fusion;

namespace {

const VolumeSequence& mrPhantom() {
    static const VolumeSequence seq = [] {
        PhantomOptions o;
        o.size = 64;
        o.phases = 10;
        return makeHeartPhantom(o);
    }();
    return seq;
}

std::uint8_t pixel(const VolumeSequence& planes, std::size_t frame, int i, int j) {
    return std::uint8_t((*planes.frames[frame])[std::size_t(j) * planes.geometry.dims.x + i]);
}

// Correlation of a simulated frame with the ground-truth tissue map at `truthPose`'s pixels,
// over the fan: the analytic phantom (as the MR phantom stores it, 0..40000) through the same
// window and echo model as the simulation (blood dark, myocardium bright).
double correlationWithPhantom(const VolumeSequence& planes, std::size_t frame, const CardiacView& truth) {
    const UltrasoundSimulation sim;  // the default echo model and window
    const auto [lo, hi] = simulationWindow(mrPhantom(), sim);
    std::vector<double> simulated, analytic;
    for (int j = 0; j < truth.pose.size.y; ++j)
        for (int i = 0; i < truth.pose.size.x; ++i) {
            if (!truth.sector.contains(truth.pose, i, j)) continue;
            simulated.push_back(pixel(planes, frame, i, j));
            const double mr = 40000.0 * phantomIntensity(truth.pose.pixelCentre(i, j), planes.framePhases[frame]);
            analytic.push_back(echoTruth(sim, lo, hi, mr));
        }
    return normalizedCorrelation(simulated, analytic);
}

UltrasoundSimulation simulationOf(const CardiacView& view, bool speckle) {
    UltrasoundSimulation sim;
    sim.pose = view.pose;
    sim.sector = view.sector;
    sim.speckle.enabled = speckle;
    return sim;
}

}  // namespace

TEST(SimulatedUltrasound, PhantomGeometryMatchesThePhantom) {
    const PhantomHeartGeometry h = phantomHeartGeometry();
    EXPECT_NEAR(phantomIntensity(h.lvCentre, 0.0), 0.95, 1e-9);  // blood pool
    // Between the inner (36 mm) and outer (46 mm) half-lengths along the axis: myocardium.
    EXPECT_NEAR(phantomIntensity(h.lvCentre + h.baseToApex * 41.0, 0.0), 0.45, 1e-9);
    EXPECT_NEAR(phantomIntensity(h.lvCentre - h.baseToApex * 41.0, 0.0), 0.45, 1e-9);
    // Just beyond the apex: torso background.
    EXPECT_NEAR(phantomIntensity(h.lvCentre + h.baseToApex * 50.0, 0.0), 0.12, 1e-9);
    EXPECT_GT(h.baseToApex.x, 0.0);  // left
    EXPECT_LT(h.baseToApex.y, 0.0);  // anterior
    EXPECT_LT(h.baseToApex.z, 0.0);  // inferior
}

TEST(SimulatedUltrasound, GeometryPlacesEveryPixelOnThePlane) {
    const CardiacView view = phantomApicalFourChamber(0.8, 96);
    const VolumeSequence planes = simulatePlane(mrPhantom(), simulationOf(view, true));
    EXPECT_EQ(planes.geometry.dims, ivec3(96, 96, 1));
    EXPECT_EQ(planes.scalarType, ScalarType::UInt8);
    EXPECT_EQ(planes.frameCount(), mrPhantom().frameCount());
    EXPECT_EQ(planes.framePhases, mrPhantom().framePhases);
    EXPECT_EQ(planes.timing(), mrPhantom().timing());  // the cycle, frame time and ED/ES frames too
    EXPECT_NO_THROW(planes.validate());
    const dmat4 worldFromIndex = planes.geometry.worldFromIndex();
    for (ivec2 p : {ivec2(0, 0), ivec2(95, 0), ivec2(17, 63), ivec2(95, 95)})
        EXPECT_LT(glm::length(transformPoint(worldFromIndex, dvec3(p, 0.0)) - view.pose.pixelCentre(p.x, p.y)), 1e-9);
    // The probe (top-centre pixel) sits 8 mm beyond the apex.
    const PhantomHeartGeometry h = phantomHeartGeometry();
    const dvec3 probe = view.pose.pixelCentre(0, 0) + view.pose.uAxis * (0.5 * 95 * 0.8);
    EXPECT_LT(glm::length(probe - (h.lvCentre + h.baseToApex * 54.0)), 1e-9);
    EXPECT_NEAR(glm::dot(view.pose.vAxis, -h.baseToApex), 1.0, 1e-12);
}

TEST(SimulatedUltrasound, PlaneMatchesPhantomAtItsPoseAndNotFiveMillimetresOff) {
    // The plane cut from the voxelized MR phantom (2.5 mm voxels, 2 % noise) matches the analytic
    // phantom at the same points; cut 5 mm off it does not. Off along the normal the smooth
    // ellipsoids change slowly (the short axis barely at all: the LV is a cylinder-like 92 mm
    // along it), so the clear drop is asked for in-plane, where every edge moves by 5 mm: about
    // 0.997 at the pose against 0.87 to 0.95 off it (the smallest drop, 0.048, is along v).
    for (const CardiacView& view : {phantomApicalFourChamber(0.8, 160), phantomShortAxis(0.8, 160)}) {
        const VolumeSequence atPose = simulatePlane(mrPhantom(), simulationOf(view, false));
        for (const dvec3 offset : {view.pose.uAxis * 5.0, view.pose.vAxis * 5.0, view.pose.normal() * 5.0}) {
            CardiacView shifted = view;
            shifted.pose = view.pose.translated(offset);
            const VolumeSequence offPose = simulatePlane(mrPhantom(), simulationOf(shifted, false));
            const bool inPlane = std::abs(glm::dot(offset, view.pose.normal())) < 1e-9;
            for (std::size_t f = 0; f < atPose.frameCount(); ++f) {
                const double at = correlationWithPhantom(atPose, f, view);
                const double off = correlationWithPhantom(offPose, f, view);
                EXPECT_GE(at, 0.95) << view.name << " frame " << f;
                if (inPlane)
                    EXPECT_LT(off, at - 0.03) << view.name << " frame " << f << ": at pose " << at << ", 5 mm off " << off;
                else
                    EXPECT_LT(off, at) << view.name << " frame " << f;
            }
        }
    }
}

TEST(SimulatedUltrasound, SpeckleKeepsAlignmentButLowersCorrelation) {
    const CardiacView view = phantomApicalFourChamber(0.8, 160);
    const VolumeSequence speckled = simulatePlane(mrPhantom(), simulationOf(view, true));
    const double c = correlationWithPhantom(speckled, 0, view);
    EXPECT_GT(c, 0.4);
    EXPECT_LT(c, 0.95);
}

TEST(SimulatedUltrasound, OutsideTheFanIsZeroInsideAtLeastOne) {
    const CardiacView view = phantomShortAxis(0.8, 128);
    const VolumeSequence planes = simulatePlane(mrPhantom(), simulationOf(view, true));
    int inside = 0, outside = 0;
    for (std::size_t f = 0; f < planes.frameCount(); ++f)
        for (int j = 0; j < 128; ++j)
            for (int i = 0; i < 128; ++i) {
                const std::uint8_t v = pixel(planes, f, i, j);
                if (view.sector.contains(view.pose, i, j)) {
                    EXPECT_GE(v, 1) << i << "," << j;
                    ++inside;
                } else {
                    EXPECT_EQ(v, 0) << i << "," << j;
                    ++outside;
                }
            }
    EXPECT_GT(inside, 0);
    EXPECT_GT(outside, 0);
    // The fan's edges: straight down from the apex is inside, the top corners are outside.
    EXPECT_TRUE(view.sector.contains(view.pose, 63.5, 100));
    EXPECT_FALSE(view.sector.contains(view.pose, 0, 5));
    EXPECT_FALSE(view.sector.contains(view.pose, 127, 5));
    // Exactly at the half angle (35 degrees) from the apex at (63.5, 0).
    const double j = 60.0, di = j * std::tan(glm::radians(35.0));
    EXPECT_TRUE(view.sector.contains(view.pose, 63.5 + di * 0.999, j));
    EXPECT_FALSE(view.sector.contains(view.pose, 63.5 + di * 1.01, j));
}

TEST(SimulatedUltrasound, SpeckleIsSeededWithMeanOne) {
    const std::vector<float> a = speckleField(ivec3(64, 64, 1), ivec3(1, 1, 0), 5);
    const std::vector<float> b = speckleField(ivec3(64, 64, 1), ivec3(1, 1, 0), 5);
    const std::vector<float> c = speckleField(ivec3(64, 64, 1), ivec3(1, 1, 0), 6);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    double mean = 0.0;
    for (float v : speckleField(ivec3(256, 256, 1), ivec3(0), 9)) mean += v;
    mean /= 256.0 * 256.0;
    EXPECT_NEAR(mean, 1.0, 0.01);
}

TEST(SimulatedUltrasound, TrilinearSamplerIsExactForLinearData) {
    // A linear ramp in x is reproduced exactly at any point inside the grid.
    VolumeSequence seq;
    seq.geometry.dims = ivec3(8, 4, 3);
    seq.geometry.spacing = dvec3(2.0, 1.0, 3.0);
    seq.geometry.origin = dvec3(10.0, 0.0, 0.0);
    seq.scalarType = ScalarType::Float32;
    auto data = std::make_shared<std::vector<std::byte>>(seq.geometry.voxelCount() * 4);
    auto* f = reinterpret_cast<float*>(data->data());
    for (std::size_t i = 0; i < seq.geometry.voxelCount(); ++i) f[i] = float(i % 8) * 10.0f;
    seq.frames = {data};
    seq.setEvenPhases();
    const TrilinearSampler sample(seq);
    EXPECT_NEAR(sample(0, dvec3(13.0, 1.3, 4.1), -1.0), 15.0, 1e-9);  // x index 1.5
    EXPECT_NEAR(sample(0, dvec3(10.0 + 2.0 * 6.25, 2.9, 0.0), -1.0), 62.5, 1e-9);
    EXPECT_EQ(sample(0, dvec3(8.0, 0.0, 0.0), -1.0), -1.0);  // more than half a voxel outside
}

TEST(SimulatedUltrasound, PhantomViewHasItsOwnFrameCount) {
    const VolumeSequence a4c = simulatePhantomView(phantomApicalFourChamber(1.0, 64), 30, {true, 3, 0.6});
    EXPECT_EQ(a4c.frameCount(), 30u);
    EXPECT_NEAR(a4c.framePhases[15], 0.5, 1e-12);
    EXPECT_EQ(a4c.geometry.dims.z, 1);
}

TEST(SimulatedUltrasound, VolumeLinesUpWithThePhantomOnlyWhenRegistered) {
    PhantomVolumeOptions o;
    o.speckle.enabled = false;
    const SimulatedUltrasoundVolume us = simulatePhantomVolume(o);
    ASSERT_EQ(us.sequence.frameCount(), 13u);
    ASSERT_EQ(us.registration.referenceFromModality.size(), 13u);
    EXPECT_GT(us.sequence.geometry.spacing.x, mrPhantom().geometry.spacing.x);  // coarser grid
    const dmat4 worldFromIndex = us.sequence.geometry.worldFromIndex();
    for (std::size_t f : {std::size_t(0), std::size_t(4), std::size_t(9)}) {
        const double phi = us.sequence.framePhases[f];
        const dmat4 registered = us.registration.at(phi);
        std::vector<double> values, truthRegistered, truthUnregistered;
        int zeros = 0;
        for (int z = 0; z < o.size; z += 2)
            for (int y = 0; y < o.size; y += 2)
                for (int x = 0; x < o.size; x += 2) {
                    const double v = us.sequence.value(f, (std::size_t(z) * o.size + y) * o.size + x);
                    if (v == 0.0) {
                        ++zeros;
                        continue;
                    }
                    const dvec3 m = transformPoint(worldFromIndex, dvec3(x, y, z));
                    values.push_back(v);
                    truthRegistered.push_back(o.echo.brightness(phantomIntensity(transformPoint(registered, m), phi)));
                    truthUnregistered.push_back(o.echo.brightness(phantomIntensity(m, phi)));
                }
        EXPECT_GT(zeros, 0);  // the cone leaves the box corners empty
        const double with = normalizedCorrelation(values, truthRegistered);
        const double without = normalizedCorrelation(values, truthUnregistered);
        EXPECT_GT(with, 0.99) << "frame " << f;
        EXPECT_LT(without, with - 0.05) << "frame " << f;
    }
    // The registration is a rigid motion of a few mm that changes over the beat.
    const dmat4 r0 = us.registration.referenceFromModality[0], r6 = us.registration.referenceFromModality[6];
    EXPECT_NEAR(glm::determinant(dmat3(r0)), 1.0, 1e-12);
    EXPECT_GT(glm::length(dvec3(r0[3]) - dvec3(r6[3])), 1.0);
}

TEST(SimulatedUltrasound, EchoDefaultHasDarkBloodBrightMyocardiumAndVisibleSpeckle) {
    // The phantom's apical four-chamber view as the demo writes it (1.5 mm grains).
    const CardiacView view = phantomApicalFourChamber(0.6, 224);
    const VolumeSequence echo = simulatePhantomView(view, 1, {true, 1, 1.5});
    const PhantomHeartGeometry h = phantomHeartGeometry();
    const auto pixelOf = [&](const dvec3& p) {
        const dvec3 d = p - view.pose.origin;
        return ivec2(int(std::lround(glm::dot(d, view.pose.uAxis) / 0.6)), int(std::lround(glm::dot(d, view.pose.vAxis) / 0.6)));
    };
    // Mean and relative spread of a 9 x 9 patch.
    const auto patch = [&](ivec2 c) {
        double sum = 0.0, sq = 0.0;
        for (int dy = -4; dy <= 4; ++dy)
            for (int dx = -4; dx <= 4; ++dx) {
                const double v = pixel(echo, 0, c.x + dx, c.y + dy);
                sum += v;
                sq += v * v;
            }
        const double mean = sum / 81.0;
        return dvec2(mean, std::sqrt(std::max(sq / 81.0 - mean * mean, 0.0)) / mean);
    };
    const dvec2 blood = patch(pixelOf(h.lvCentre));
    const dvec2 wall = patch(pixelOf(h.lvCentre + h.baseToApex * 41.0));  // the apical wall
    EXPECT_LT(blood.x, 40.0) << "the blood pool is not dark";
    EXPECT_GT(wall.x, 120.0) << "the myocardium is not bright";
    EXPECT_GT(wall.x, 4.0 * blood.x);
    EXPECT_GT(wall.y, 0.15) << "no speckle texture in the myocardium";
}
