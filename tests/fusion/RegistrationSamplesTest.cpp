// The registration's resampling: the MR resliced at a moving grid's points for a pose equals
// the analytic field there (trilinear interpolation reproduces a linear field exactly), NaN
// outside the MR; the gradient magnitude of a linear field is its slope; the moving grid's
// coarse samples are block means at the blocks' centres, and blocks touching the sector's edge
// are masked out.
#include "fusion/registration/GridFilters.h"
#include "fusion/registration/RegistrationSamples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace phasecast;

namespace {

// A float volume with value(x) = 3 x_L - 2 x_P + 0.5 x_S + 10 at every voxel centre (world, mm),
// on an oblique, anisotropic grid.
fusion::VolumeSequence linearVolume() {
    fusion::VolumeSequence v;
    v.geometry.dims = {20, 16, 8};
    v.geometry.spacing = {1.5, 1.25, 4.0};
    v.geometry.origin = {-10.0, 5.0, 2.0};
    v.geometry.direction = dmat3(glm::rotate(dmat4(1.0), 0.3, glm::normalize(dvec3(1, 2, 3))));
    v.scalarType = fusion::ScalarType::Float32;
    auto data = std::make_shared<std::vector<std::byte>>(v.geometry.voxelCount() * 4);
    const dmat4 w = v.geometry.worldFromIndex();
    std::size_t k = 0;
    for (int z = 0; z < 8; ++z)
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 20; ++x, ++k) {
                const dvec3 p = transformPoint(w, dvec3(x, y, z));
                const float f = float(3 * p.x - 2 * p.y + 0.5 * p.z + 10);
                std::memcpy(data->data() + k * 4, &f, 4);
            }
    v.frames.push_back(data);
    v.framePhases = {0.0};
    return v;
}

double field(const dvec3& p) { return 3 * p.x - 2 * p.y + 0.5 * p.z + 10; }

fusion::VolumeSequence plane(ivec2 size, double pixelMm) {
    fusion::VolumeSequence s;
    s.geometry.dims = {size, 1};
    s.geometry.spacing = {pixelMm, pixelMm, 1.0};
    s.scalarType = fusion::ScalarType::UInt8;
    auto data = std::make_shared<std::vector<std::byte>>(std::size_t(size.x) * size.y);
    for (std::size_t i = 0; i < data->size(); ++i) (*data)[i] = std::byte(i % 7);
    s.frames.push_back(data);
    s.framePhases = {0.0};
    return s;
}

}  // namespace

TEST(RegistrationSamples, ResliceOfALinearFieldIsExactAtThePosedPoints) {
    const fusion::VolumeSequence mr = linearVolume();
    const fusion::FixedVolume fixed(mr, 0, true);
    const fusion::VolumeSequence us = plane({12, 10}, 1.0);
    // The plane tilted and moved into the MR: pixel (i, j) -> modality world (i, j, 0) mm,
    // then referenceFromModality.
    const fusion::MovingGrid grid = fusion::movingGrid(us, 0, us.geometry.worldFromIndex(), {}, 1);
    const dmat4 pose = glm::translate(dmat4(1.0), dvec3(-4.0, 12.0, 14.0)) * glm::rotate(dmat4(1.0), 0.4, dvec3(0, 1, 1) / std::sqrt(2.0));
    fusion::MetricSamples s;
    fixed.resample(grid, pose, s);
    ASSERT_EQ(s.size(), 120u);
    int inside = 0;
    const auto [lo, hi] = mr.geometry.worldBounds();
    for (std::size_t i = 0; i < s.size(); ++i) {
        const dvec3 p = transformPoint(pose, grid.points[i]);
        const dvec3 index = transformPoint(glm::inverse(mr.geometry.worldFromIndex()), p);
        const bool within = glm::all(glm::greaterThanEqual(index, dvec3(0.0))) && glm::all(glm::lessThanEqual(index, dvec3(mr.geometry.dims - 1)));
        if (within) {
            ++inside;
            EXPECT_NEAR(s.mr[i], field(p), 1e-3) << i;
            EXPECT_EQ(s.us[i], double(i % 7));
        }
        const bool beyond = !glm::all(glm::greaterThanEqual(index, dvec3(-0.5))) || !glm::all(glm::lessThanEqual(index, dvec3(mr.geometry.dims) - 0.5));
        if (beyond) {
            EXPECT_TRUE(std::isnan(s.mr[i])) << "outside the MR must not count, sample " << i;
        }
    }
    EXPECT_GT(inside, 40);
    (void)lo, (void)hi;
}

TEST(RegistrationSamples, GradientMagnitudeOfALinearFieldIsItsSlopeInMillimetres) {
    const fusion::VolumeSequence g = fusion::gradientMagnitude(linearVolume(), 0);
    const double slope = std::sqrt(9.0 + 4.0 + 0.25);
    for (std::size_t i = 0; i < g.geometry.voxelCount(); ++i) ASSERT_NEAR(g.value(0, i), slope, 1e-4) << i;
}

TEST(RegistrationSamples, CoarseGridIsBlockMeansAtBlockCentresWithEdgeBlocksMasked) {
    const fusion::VolumeSequence us = plane({8, 6}, 0.5);
    std::vector<std::uint8_t> sector(48, 1);
    sector[5 * 8 + 7] = 0;  // the last pixel: its block must drop out
    const fusion::MovingGrid g = fusion::movingGrid(us, 0, us.geometry.worldFromIndex(), sector, 2);
    ASSERT_EQ(g.dims, ivec3(4, 3, 1));
    EXPECT_DOUBLE_EQ(g.spacingMm, 1.0);
    // Block (1, 1) holds pixels (2..3, 2..3): values (y * 8 + x) % 7 = 4, 5, 5, 6.
    EXPECT_DOUBLE_EQ(g.values[1 * 4 + 1], (4 + 5 + 5 + 6) / 4.0);
    EXPECT_EQ(g.points[1 * 4 + 1], dvec3(1.25, 1.25, 0.0));  // centre of pixels 2..3 at 0.5 mm
    EXPECT_EQ(g.mask[2 * 4 + 3], 0);
    EXPECT_EQ(g.mask[2 * 4 + 2], 1);
}

TEST(GridFilters, BoxErosionShrinksACubeAndDilationRestoresIt) {
    const ivec3 dims(16, 16, 16);
    std::vector<std::uint8_t> cube(16 * 16 * 16, 0);
    for (int z = 3; z < 13; ++z)
        for (int y = 3; y < 13; ++y)
            for (int x = 3; x < 13; ++x) cube[(z * 16 + y) * 16 + x] = 1;
    const auto eroded = fusion::erodeMask(cube, dims, ivec3(2));
    const auto restored = fusion::dilateMask(eroded, dims, ivec3(2));
    for (int z = 0; z < 16; ++z)
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const std::size_t i = (z * 16 + y) * 16 + x;
                const bool inner = x >= 5 && x < 11 && y >= 5 && y < 11 && z >= 5 && z < 11;
                ASSERT_EQ(eroded[i], inner ? 1 : 0) << x << " " << y << " " << z;
                ASSERT_EQ(restored[i], cube[i]) << x << " " << y << " " << z;
            }
    // The grid's faces are outside: a full grid loses its border.
    const auto full = fusion::erodeMask(std::vector<std::uint8_t>(16 * 16 * 16, 1), dims, ivec3(1, 1, 0));
    EXPECT_EQ(full[(8 * 16 + 8) * 16 + 0], 0);
    EXPECT_EQ(full[(0 * 16 + 8) * 16 + 8], 1) << "no erosion along z with radius 0";
}

TEST(GridFilters, MaskedSmoothingKeepsAConstantInsideAndIgnoresTheOutside) {
    const ivec3 dims(12, 10, 1);
    std::vector<float> v(120, 0.0f);
    std::vector<std::uint8_t> mask(120, 0);
    for (int y = 2; y < 8; ++y)
        for (int x = 2; x < 9; ++x) v[y * 12 + x] = 5.0f, mask[y * 12 + x] = 1;
    fusion::gaussianSmooth(v, dims, dvec3(1.5, 1.5, 0.0), mask);
    for (std::size_t i = 0; i < 120; ++i)
        if (mask[i]) {
            EXPECT_NEAR(v[i], 5.0f, 1e-5) << i;  // the black outside did not bleed in
        }
    // Unmasked: a linear ramp stays linear away from the clamped faces.
    std::vector<float> ramp(120);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 12; ++x) ramp[y * 12 + x] = float(2 * x + 3 * y);
    fusion::gaussianSmooth(ramp, dims, dvec3(0.8, 0.8, 0.0));
    EXPECT_NEAR(ramp[5 * 12 + 6], 2 * 6 + 3 * 5, 1e-4);
}

TEST(RegistrationSamples, GaussianLevelsSampleTheSmoothedFrameAtTheirPointsAndErodeTheSupport) {
    // A linear field in pixels (Gaussian smoothing keeps it away from the faces): each coarse
    // sample equals the field at its own point, the pixel x * f + f / 2.
    fusion::VolumeSequence us = plane({24, 20}, 0.5);
    us.scalarType = fusion::ScalarType::Float32;
    auto data = std::make_shared<std::vector<std::byte>>(24 * 20 * 4);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 24; ++x) {
            const float f = float(x + 2 * y);
            std::memcpy(data->data() + (y * 24 + x) * 4, &f, 4);
        }
    us.frames = {data};
    fusion::PyramidOptions pyramid;
    pyramid.gaussian = true;
    pyramid.supportErosionMm = 1.0;  // two pixels of 0.5 mm
    const fusion::MovingGrid g = fusion::movingGrid(us, 0, us.geometry.worldFromIndex(), {}, 4, pyramid);
    ASSERT_EQ(g.dims, ivec3(6, 5, 1));
    EXPECT_DOUBLE_EQ(g.spacingMm, 2.0);
    EXPECT_DOUBLE_EQ(g.smoothingMm, 1.0);
    // Sample (2, 2) sits on pixel (10, 10), far from the faces.
    EXPECT_EQ(g.points[2 * 6 + 2], dvec3(5.0, 5.0, 0.0));
    EXPECT_NEAR(g.values[2 * 6 + 2], 10 + 2 * 10, 1e-3);
    // Sample (0, 0) sits on pixel (2, 2): exactly on the eroded border, still in; a 3-pixel
    // erosion takes it out.
    EXPECT_EQ(g.mask[0], 1);
    pyramid.supportErosionMm = 1.5;
    EXPECT_EQ(fusion::movingGrid(us, 0, us.geometry.worldFromIndex(), {}, 4, pyramid).mask[0], 0);
}
