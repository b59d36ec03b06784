// A gated multi-phase MR series written here with GDCM (oblique, files named out of order,
// per-slice trigger jitter) must come back as one volume per phase with the right phases,
// spacing and world positions; a broken series must be refused naming the tag.
#include "DicomFixtures.h"
#include "support/TestData.h"

#include "io/dicom/DicomReader.h"
#include "io/InputError.h"
#include "io/VolumeReader.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::io;

namespace {

constexpr int kPhases = 3, kSlices = 4;
constexpr double kPitch = 2.5, kNominalMs = 900.0;
const dvec3 kOrigin(-40.0, 12.5, 30.0);

struct Series {
    dvec3 row, column, normal;
};

Series obliqueAxes() {
    // Rotated about two axes: no axis of the grid is aligned with LPS.
    const double a = 0.4, b = -0.25;
    const dmat3 rz(dvec3(std::cos(a), std::sin(a), 0), dvec3(-std::sin(a), std::cos(a), 0), dvec3(0, 0, 1));
    const dmat3 rx(dvec3(1, 0, 0), dvec3(0, std::cos(b), std::sin(b)), dvec3(0, -std::sin(b), std::cos(b)));
    const dmat3 r = rz * rx;
    return {r[0], r[1], glm::cross(r[0], r[1])};
}

// Value of pixel (i, j) of slice k in phase p.
std::int16_t marked(int i, int j, int k, int p) { return std::int16_t(i + 10 * j + 100 * k + 1000 * p); }

void writeSeries(const std::filesystem::path& dir, bool dropOne = false) {
    const Series axes = obliqueAxes();
    int instance = 1;
    for (int p = 0; p < kPhases; ++p)
        for (int k = 0; k < kSlices; ++k) {
            if (dropOne && p == 1 && k == 2) continue;
            test::MrSlice s;
            s.position = kOrigin + double(k) * kPitch * axes.normal;
            s.rowDirection = axes.row;
            s.columnDirection = axes.column;
            s.pixelSpacing = dvec2(0.7, 0.9);
            s.triggerTimeMs = 300.0 * p + 1.0 * k;  // each slice its own breath-hold: a few ms apart
            s.nominalIntervalMs = kNominalMs;
            s.instanceNumber = instance++;
            for (int j = 0; j < s.rows; ++j)
                for (int i = 0; i < s.columns; ++i) s.pixels.push_back(marked(i, j, k, p));
            // Names in neither slice nor phase order.
            const int scrambled = ((p * kSlices + k) * 5) % (kPhases * kSlices);  // 5 is prime to 12: a permutation
            test::writeMrSlice(s, dir / ("IM" + std::to_string(scrambled) + ".dcm"));
        }
}

}  // namespace

TEST(DicomSeries, GroupsPhasesByTriggerTimeOnAnObliqueGrid) {
    const auto dir = test::scratchDir("dicom-series");
    writeSeries(dir);
    const fusion::VolumeSequence seq = readVolumeSequence(dir);  // through the dispatch

    ASSERT_EQ(seq.frameCount(), std::size_t(kPhases));
    EXPECT_EQ(seq.geometry.dims, ivec3(6, 5, kSlices));
    EXPECT_EQ(seq.scalarType, fusion::ScalarType::Int16);
    EXPECT_TRUE(seq.spatiallyCalibrated);
    EXPECT_NEAR(seq.geometry.spacing.x, 0.7, 1e-9);
    EXPECT_NEAR(seq.geometry.spacing.y, 0.9, 1e-9);
    EXPECT_NEAR(seq.geometry.spacing.z, kPitch, 1e-4);  // from positions, not Slice Thickness (8)

    EXPECT_EQ(seq.phaseSource, fusion::PhaseSource::TriggerTime);
    for (int p = 0; p < kPhases; ++p)  // mean trigger of the phase over the slices / Nominal Interval
        EXPECT_NEAR(seq.framePhases[p], (300.0 * p + 1.5) / kNominalMs, 1e-9) << "phase " << p;
    EXPECT_DOUBLE_EQ(seq.cycleMs, kNominalMs);  // the cycle the phases are fractions of, as gated
    EXPECT_FALSE(seq.cycleAssumed);

    // Voxel (4, 3, 2) of phase 2: its value and where it sits in the LPS world.
    const Series axes = obliqueAxes();
    const std::size_t voxel = std::size_t(2) * 6 * 5 + 3 * 6 + 4;
    EXPECT_DOUBLE_EQ(seq.value(2, voxel), marked(4, 3, 2, 2));
    const dvec3 world = transformPoint(seq.geometry.worldFromIndex(), dvec3(4, 3, 2));
    const dvec3 expected = kOrigin + 4 * 0.7 * axes.row + 3 * 0.9 * axes.column + 2 * kPitch * axes.normal;
    EXPECT_LT(glm::length(world - expected), 0.01) << "world " << world.x << " " << world.y << " " << world.z;
}

TEST(DicomSeries, RefusesAPositionWithAMissingPhase) {
    const auto dir = test::scratchDir("dicom-series-missing");
    writeSeries(dir, /*dropOne=*/true);
    try {
        readDicomSeries(dir);
        FAIL() << "a series with a missing file was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "(0020,0032) Image Position (Patient)");
        EXPECT_NE(std::string(e.what()).find("one file per phase"), std::string::npos) << e.what();
    }
}

TEST(DicomSeries, RefusesTwoSeriesInOneFolder) {
    const auto dir = test::scratchDir("dicom-two-series");
    test::MrSlice a;
    a.pixels.assign(30, 1);
    test::writeMrSlice(a, dir / "a.dcm");
    a.seriesUid = "1.2.826.0.1.3680043.2.1125.99.2";
    a.position = dvec3(0, 0, 5);
    test::writeMrSlice(a, dir / "b.dcm");
    try {
        readDicomSeries(dir);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "(0020,000E) Series Instance UID");
    }
}

TEST(DicomSeries, SingleVolumeWithoutTriggerTimes) {
    const auto dir = test::scratchDir("dicom-volume");
    for (int k = 0; k < 3; ++k) {
        test::MrSlice s;
        s.position = dvec3(0, 0, -2.0 * k);  // descending: the stack is sorted, not taken by name
        s.instanceNumber = k + 1;
        s.pixels.assign(30, std::int16_t(k));
        test::writeMrSlice(s, dir / ("s" + std::to_string(k) + ".dcm"));
    }
    const fusion::VolumeSequence seq = readDicomSeries(dir);
    ASSERT_EQ(seq.frameCount(), 1u);
    EXPECT_EQ(seq.geometry.dims.z, 3);
    EXPECT_NEAR(seq.geometry.spacing.z, 2.0, 1e-9);
    EXPECT_NEAR(seq.geometry.origin.z, -4.0, 1e-9);
    EXPECT_DOUBLE_EQ(seq.value(0, 0), 2.0);  // the lowest slice first: s2.dcm
    EXPECT_EQ(seq.framePhases, std::vector<double>{0.0});
}
