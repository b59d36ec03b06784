// The defaults of a sparse volume (a 3D ultrasound sector in its zero padding): its windows are
// the percentiles of its signal and its camera frames the bounds of its occupied voxels, both
// computed here independently over every non-zero voxel; a volume without such padding (MR:
// noise everywhere; exactly half at its minimum; constant) keeps the percentiles of all its
// voxels and the bounds of its grid (fusion/DefaultScene.h, fusion/VolumePadding.h).
#include "fusion/DefaultScene.h"
#include "fusion/SceneFrame.h"
#include "fusion/SliceDrawing.h"
#include "fusion/Views.h"
#include "fusion/VolumePadding.h"
#include "support/DefaultSceneVolumes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace phasecast;
using namespace phasecast::fusion;
using namespace phasecast::test;

namespace {
// A scan sector in zero padding: a ball of noisy signal (values 5..105) in a 64 x 60 x 36 grid
// (138k voxels: every voxel is sampled), off the grid's centre, the rest exactly 0.
struct SparseVolume {
    std::shared_ptr<VolumeSequence> seq;
    std::vector<double> signal, all;  // the voxel values, independently of the code under test
    dvec3 occupiedLo{1e300}, occupiedHi{-1e300};  // world bounds of the non-zero voxels' edges
};
SparseVolume sparseVolume() {
    VolumeGeometry g;
    g.dims = {64, 60, 36};
    g.spacing = {0.4, 0.4, 0.5};
    g.direction = obliqueDirection(40.0, {0.6, -0.4, 1.0});
    g.origin = dvec3(30.0, -12.0, 5.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> noise(5.0, 105.0);
    std::vector<float> values(g.voxelCount());
    for (float& v : values) v = float(noise(rng));
    const dvec3 centre(40.0, 22.0, 14.0);
    const auto inside = [&](ivec3 i) { return glm::length(dvec3(i) - centre) < 14.0; };
    SparseVolume s;
    s.seq = floatVolume(g, [&](ivec3 i) {
        const std::size_t k = (std::size_t(i.z) * g.dims.y + i.y) * g.dims.x + i.x;
        return inside(i) ? double(values[k]) : 0.0;
    });
    const dmat4 worldFromIndex = g.worldFromIndex();
    for (int z = 0; z < g.dims.z; ++z)
        for (int y = 0; y < g.dims.y; ++y)
            for (int x = 0; x < g.dims.x; ++x) {
                const std::size_t k = (std::size_t(z) * g.dims.y + y) * g.dims.x + x;
                const double v = inside({x, y, z}) ? double(values[k]) : 0.0;
                s.all.push_back(v);
                if (v == 0.0) continue;
                s.signal.push_back(v);
                for (int c = 0; c < 8; ++c) {  // the voxel's corners
                    const dvec3 p = transformPoint(worldFromIndex, dvec3(x, y, z) + dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1) - 0.5);
                    s.occupiedLo = glm::min(s.occupiedLo, p);
                    s.occupiedHi = glm::max(s.occupiedHi, p);
                }
            }
    return s;
}
}  // namespace

TEST(DefaultWindow, ASparseVolumeIsWindowedByThePercentilesOfItsSignal) {
    const SparseVolume s = sparseVolume();
    ASSERT_GT(s.all.size() - s.signal.size(), s.all.size() / 2) << "the test needs more than half padding";
    ASSERT_LT(s.all.size(), 200000u) << "every voxel sampled: the percentiles can be compared exactly";
    EXPECT_EQ(paddingValue(*s.seq), 0.0);
    const auto [lo, hi] = presetWindow("cardiac-mr", *s.seq);
    EXPECT_EQ(lo, percentile(s.signal, 0.01));
    EXPECT_EQ(hi, percentile(s.signal, 0.995));
    const auto [ulo, uhi] = presetWindow("ultrasound", *s.seq);
    EXPECT_EQ(ulo, percentile(s.signal, 0.005));
    EXPECT_EQ(uhi, percentile(s.signal, 0.995));
    // Over all voxels (the padding counted) the window would start at 0 and end far inside
    // the signal's range: the washed-out picture this replaces.
    EXPECT_EQ(percentile(s.all, 0.01), 0.0);
    EXPECT_LT(percentile(s.all, 0.995), percentile(s.signal, 0.96));
    // The default scene of a volume with padding (a 3D ultrasound sector) takes the ultrasound
    // preset (issue 22), over the signal's window too.
    EXPECT_STREQ(defaultPreset(*s.seq), "ultrasound");
    const TransferFunction tf = sceneForVolume(s.seq).volumes[0].transferFunction;
    EXPECT_EQ(tf.lo(), ulo);
    EXPECT_EQ(tf.hi(), uhi);
    // And the slice views' automatic window (1st to 99th percentile) is the signal's too.
    EXPECT_EQ(automaticWindow(s.seq), dvec2(percentile(s.signal, 0.01), percentile(s.signal, 0.99)));
}

TEST(DefaultWindow, AVolumeWithoutPaddingKeepsThePercentilesOfAllItsVoxels) {
    // MR: noise everywhere, the minimum held by a few voxels (ACDC: at most 0.14 %), and a
    // volume exactly half at its minimum: both keep every voxel in their percentiles.
    VolumeGeometry g;
    g.dims = {50, 40, 30};
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(300.0, 80.0);
    std::vector<double> values;
    const auto mr = floatVolume(g, [&](ivec3) {
        values.push_back(std::round(std::max(0.0, noise(rng))));
        return values.back();
    });
    EXPECT_EQ(paddingValue(*mr), std::nullopt);
    EXPECT_EQ(presetWindow("cardiac-mr", *mr), std::pair(percentile(values, 0.01), percentile(values, 0.995)));
    const auto half = floatVolume(g, [](ivec3 i) { return i.x < 25 ? 0.0 : 1.0 + i.y; });
    EXPECT_EQ(paddingValue(*half), std::nullopt) << "exactly half is not more than half";
    const auto constant = floatVolume(g, [](ivec3) { return 7.0; });
    EXPECT_EQ(paddingValue(*constant), std::nullopt) << "a constant volume is all data";
    EXPECT_EQ(presetWindow("cardiac-mr", *constant), std::pair(7.0, 8.0));
}

TEST(DefaultCamera, FramesTheOccupiedVoxelsOfASparseVolume) {
    const SparseVolume s = sparseVolume();
    const auto [lo, hi] = occupiedWorldBounds(*s.seq);
    // The bounds of the voxels with signal, against the corners of every such voxel: exact up
    // to rounding (the corners' box of an axis-aligned voxel cube is its centre +- half extent).
    EXPECT_LT(glm::distance(lo, s.occupiedLo), 1e-9);
    EXPECT_LT(glm::distance(hi, s.occupiedHi), 1e-9);
    const Camera c = sceneForVolume(s.seq).camera;
    const dvec3 centre = 0.5 * (s.occupiedLo + s.occupiedHi);
    EXPECT_LT(glm::distance(c.target, centre), 1e-9) << "aimed at the signal, not at the grid's box";
    const Camera fitted = Camera::standardView(AnatomicalView::Anterior, s.occupiedLo, s.occupiedHi);
    EXPECT_NEAR(c.distance(), fitted.distance(), 1e-9) << "as close as the signal's bounding sphere allows";
    const auto [glo, ghi] = s.seq->geometry.worldBounds();
    EXPECT_LT(c.distance(), 0.6 * Camera::standardView(AnatomicalView::Anterior, glo, ghi).distance());
}

TEST(DefaultCamera, AVolumeWithoutPaddingIsFramedByItsGrid) {
    VolumeGeometry g;
    g.dims = {30, 20, 10};
    g.direction = obliqueDirection(30.0, {1.0, 1.0, 0.0});
    const auto seq = floatVolume(g, [](ivec3 i) { return i.x < 2 ? 0.0 : 5.0 + i.z; });  // a few zero columns: no padding
    const auto [lo, hi] = occupiedWorldBounds(*seq);
    const auto [glo, ghi] = g.worldBounds();
    EXPECT_EQ(lo, glo);
    EXPECT_EQ(hi, ghi);
    const Camera c = sceneForVolume(seq).camera;
    EXPECT_LT(glm::distance(c.target, 0.5 * (glo + ghi)), 1e-12);
}

TEST(DefaultSliceViews, FitAndCentreOnTheSignalOfASparseVolume) {
    const SparseVolume s = sparseVolume();
    Scene scene = sceneForVolume(s.seq);
    const auto [lo, hi] = sliceFitBounds(scene, frameAt(scene, 0.0));
    EXPECT_LT(glm::distance(lo, s.occupiedLo), 1e-9);
    EXPECT_LT(glm::distance(hi, s.occupiedHi), 1e-9);
    EXPECT_LT(glm::distance(centredCursor(scene).world, 0.5 * (s.occupiedLo + s.occupiedHi)), 1e-9);
    // An axial slice (left-right across, anterior-posterior up) fits the signal's box with the
    // views' 4 % margin.
    ViewState axial;
    axial.spec = *ViewSpec::parse("axial");
    const SliceGeometry g = sliceGeometry(scene, frameAt(scene, 0.0), axial, centredCursor(scene), ivec2(200, 200));
    const dvec3 extent = s.occupiedHi - s.occupiedLo;
    EXPECT_NEAR(g.mmPerPixel, 1.04 * std::max(extent.x, extent.y) / 200.0, 1e-9);
}

TEST(DefaultCamera, FramesTheSignalOfEveryFrameOfASparseSequence) {
    // A ball in zero padding that moves from frame to frame: every frame's ball stays in view.
    VolumeGeometry g;
    g.dims = {60, 20, 20};
    const auto seq = floatVolume(g, [](ivec3 i) { return glm::length(dvec3(i) - dvec3(8, 10, 10)) < 5.0 ? 1.0 : 0.0; }, 1);
    auto frame1 = floatVolume(g, [](ivec3 i) { return glm::length(dvec3(i) - dvec3(50, 10, 10)) < 5.0 ? 1.0 : 0.0; }, 1);
    seq->frames.push_back(frame1->frames[0]);
    seq->setEvenPhases();
    const auto [lo0, hi0] = occupiedWorldBounds(*seq, 0);
    const auto [lo1, hi1] = occupiedWorldBounds(*seq, 1);
    EXPECT_LT(hi0.x, lo1.x) << "the two frames' balls do not overlap";
    const auto bounds = signalBounds(seq);
    ASSERT_TRUE(bounds);
    EXPECT_EQ(bounds->first, glm::min(lo0, lo1));
    EXPECT_EQ(bounds->second, glm::max(hi0, hi1));
    const Camera c = sceneForVolume(seq).camera;
    EXPECT_LT(glm::distance(c.target, 0.5 * (bounds->first + bounds->second)), 1e-9);
}
