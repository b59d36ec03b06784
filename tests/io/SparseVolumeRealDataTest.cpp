// Real data: the default window and camera of the RESECT 3D ultrasound (an oblique grid of which
// about 5 % of the voxels, the scan sector, are not exactly 0) come from the sector alone, checked
// against every non-zero voxel counted here; ACDC's cines have no padding, so their windows and
// cameras are those of all their voxels, as before. PLUS's reconstructed volumes are sparse too.
#include "fusion/DefaultScene.h"
#include "fusion/VolumePadding.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace phasecast;
using namespace phasecast::test;

namespace {
// The fraction of `sorted` below v: where v ranks among the values.
double rankOf(const std::vector<double>& sorted, double v) {
    return double(std::lower_bound(sorted.begin(), sorted.end(), v) - sorted.begin()) / double(sorted.size());
}
}  // namespace

TEST(SparseVolumeRealData, ResectIsWindowedOverItsSectorAndFramedOnIt) {
    PHASECAST_REQUIRE_DATA("us-3d-resect/Case3-US.nii.gz");
    const auto seq = std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(dataDir() / "us-3d-resect/Case3-US.nii.gz"));
    const fusion::VolumeGeometry& g = seq->geometry;
    std::vector<double> signal;
    dvec3 lo(1e300), hi(-1e300);
    const dmat4 worldFromIndex = g.worldFromIndex();
    std::size_t i = 0;
    for (int z = 0; z < g.dims.z; ++z)
        for (int y = 0; y < g.dims.y; ++y)
            for (int x = 0; x < g.dims.x; ++x, ++i) {
                const double v = seq->value(0, i);
                if (v == 0.0) continue;
                signal.push_back(v);
                const dvec3 p = transformPoint(worldFromIndex, dvec3(x, y, z));
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
    const double fraction = double(signal.size()) / double(g.voxelCount());
    ASSERT_GT(fraction, 0.03);
    ASSERT_LT(fraction, 0.08);
    EXPECT_EQ(fusion::paddingValue(*seq), 0.0);
    std::sort(signal.begin(), signal.end());
    // The window is taken on a strided sample of 200k voxels (about 10k of them in the sector):
    // its ends rank within half a percent of the 1st and 99.5th percentile of the whole sector.
    const auto [wlo, whi] = fusion::presetWindow("cardiac-mr", *seq);
    EXPECT_NEAR(rankOf(signal, wlo), 0.01, 0.005);
    EXPECT_NEAR(rankOf(signal, whi), 0.995, 0.004);
    // The camera is aimed at the sector's bounds (voxel centres here, edges in the code: within
    // one voxel's diagonal), and sits as close as their bounding sphere allows, not the grid's.
    const fusion::Camera c = fusion::sceneForVolume(seq).camera;
    EXPECT_LT(glm::distance(c.target, 0.5 * (lo + hi)), 0.4 * std::sqrt(3.0));
    const auto [glo, ghi] = g.worldBounds();
    const double fitted = fusion::Camera::standardView(fusion::AnatomicalView::Anterior, lo, hi).distance();
    EXPECT_NEAR(c.distance(), fitted, 0.02 * fitted);
    EXPECT_LT(c.distance(), 0.75 * fusion::Camera::standardView(fusion::AnatomicalView::Anterior, glo, ghi).distance());
}

TEST(SparseVolumeRealData, AcdcCinesHaveNoPadding) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dataDir() / "mr-4d-acdc")) {
        const auto nii = entry.path() / (entry.path().filename().string() + "_4d.nii.gz");
        if (!entry.is_directory() || !std::filesystem::exists(nii)) continue;
        SCOPED_TRACE(nii.string());
        const auto seq = io::readVolumeSequence(nii);
        EXPECT_EQ(fusion::paddingValue(seq), std::nullopt);
        const auto [lo, hi] = fusion::occupiedWorldBounds(seq);
        const auto [glo, ghi] = seq.geometry.worldBounds();
        EXPECT_EQ(lo, glo);
        EXPECT_EQ(hi, ghi);
        ++files;
    }
    EXPECT_EQ(files, 8);
}
