// Real data: the default window of the RESECT 3D ultrasound (an oblique grid of which about 5 %
// of the voxels, the scan sector, are not exactly 0) comes from the sector alone, checked against
// every non-zero voxel counted here; ACDC's cines have no padding, so their windows are those of
// all their voxels, as before.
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

TEST(SparseVolumeRealData, ResectIsWindowedOverItsSector) {
    PHASECAST_REQUIRE_DATA("us-3d-resect/Case3-US.nii.gz");
    const auto seq = std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(dataDir() / "us-3d-resect/Case3-US.nii.gz"));
    const fusion::VolumeGeometry& g = seq->geometry;
    std::vector<double> signal;
    for (std::size_t i = 0; i < g.voxelCount(); ++i)
        if (const double v = seq->value(0, i); v != 0.0) signal.push_back(v);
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
        ++files;
    }
    EXPECT_EQ(files, 8);
}
