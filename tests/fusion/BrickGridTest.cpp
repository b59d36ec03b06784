// BrickGrid against independent computations: each brick's range equals the brute-force
// min/max over the voxels [bB, bB + B] (read through VolumeSequence::value, not the typed
// buffers), every trilinear sample (clamp to edge, as the GPU filters) whose texture coordinate
// lies in a brick is bounded by that brick's range, and the occupied box holds what is occupied.
#include "fusion/BrickGrid.h"
#include "fusion/TransferFunction.h"
#include "fusion/VolumeTexels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

using namespace phasecast;
using fusion::BrickGrid;
using fusion::ScalarType;
using fusion::VolumeSequence;

namespace {

template <class T> VolumeSequence randomSequence(ScalarType type, ivec3 dims, dvec3 spacing, std::uint32_t seed) {
    VolumeSequence s;
    s.geometry.dims = dims;
    s.geometry.spacing = spacing;
    s.scalarType = type;
    s.rescaleSlope = 2.0;
    s.rescaleIntercept = -5.0;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(type == ScalarType::UInt8 || type == ScalarType::UInt16 ? 0.0 : -100.0, 100.0);
    for (int f = 0; f < 2; ++f) {
        auto bytes = std::make_shared<std::vector<std::byte>>(s.geometry.voxelCount() * sizeof(T));
        for (std::size_t i = 0; i < s.geometry.voxelCount(); ++i) {
            const T v = T(u(rng));
            std::memcpy(bytes->data() + i * sizeof(T), &v, sizeof(T));
        }
        s.frames.push_back(bytes);
        s.framePhases.push_back(0.5 * f);
    }
    return s;
}

double texel(const VolumeSequence& s, std::size_t f, ivec3 v) {
    const ivec3 d = s.geometry.dims;
    const std::size_t i = (std::size_t(v.z) * d.y + v.y) * d.x + v.x;
    return fusion::texelFromRaw(s.scalarType, (s.value(f, i) - s.rescaleIntercept) / s.rescaleSlope);
}

// Trilinear at texture coordinate tc with clamp-to-edge, as GL_LINEAR / GL_CLAMP_TO_EDGE reads.
double trilinear(const VolumeSequence& s, std::size_t f, dvec3 tc) {
    const ivec3 d = s.geometry.dims;
    const dvec3 x = tc * dvec3(d) - 0.5;
    const ivec3 i0 = ivec3(glm::floor(x));
    const dvec3 w = x - dvec3(i0);
    double sum = 0.0;
    for (int c = 0; c < 8; ++c) {
        const ivec3 o{c & 1, (c >> 1) & 1, (c >> 2) & 1};
        const ivec3 v = glm::clamp(i0 + o, ivec3(0), d - 1);
        const double weight = (o.x ? w.x : 1 - w.x) * (o.y ? w.y : 1 - w.y) * (o.z ? w.z : 1 - w.z);
        sum += weight * texel(s, f, v);
    }
    return sum;
}

// Every brick's range against the brute-force min/max over its voxels [bB, bB + B], NaN voxels
// left out (a brick of NaN only has lo > hi).
void expectExactRanges(const VolumeSequence& s, const BrickGrid& g) {
    const ivec3 B = g.brickVoxels(), d = s.geometry.dims;
    for (std::size_t f = 0; f < s.frameCount(); ++f)
        for (int bz = 0; bz < g.bricks().z; ++bz)
            for (int by = 0; by < g.bricks().y; ++by)
                for (int bx = 0; bx < g.bricks().x; ++bx) {
                    const ivec3 b{bx, by, bz};
                    double lo = 1e300, hi = -1e300;
                    const ivec3 first = b * B, last = glm::min(b * B + B, d - 1);
                    for (int z = first.z; z <= last.z; ++z)
                        for (int y = first.y; y <= last.y; ++y)
                            for (int x = first.x; x <= last.x; ++x) {
                                const double t = texel(s, f, {x, y, z});
                                if (std::isnan(t)) continue;
                                lo = std::min(lo, t);
                                hi = std::max(hi, t);
                            }
                    const std::size_t k = (std::size_t(bz) * g.bricks().y + by) * g.bricks().x + bx;
                    if (lo > hi) {
                        EXPECT_GT(g.lo(f, k), g.hi(f, k)) << "frame " << f << " brick " << k << " holds only NaN";
                        continue;
                    }
                    EXPECT_FLOAT_EQ(g.lo(f, k), float(lo)) << "frame " << f << " brick " << k;
                    EXPECT_FLOAT_EQ(g.hi(f, k), float(hi)) << "frame " << f << " brick " << k;
                }
}

template <class T> void checkBounds(ScalarType type) {
    // 4 x 3 x 1 voxels a brick (8 mm at 2, 2.7 and 10 mm), odd sizes so the last bricks are partial.
    const VolumeSequence s = randomSequence<T>(type, {13, 11, 5}, {2.0, 2.7, 10.0}, 11);
    const BrickGrid g = BrickGrid::build(s);
    ASSERT_EQ(g.brickVoxels(), ivec3(4, 3, 1));
    ASSERT_EQ(g.bricks(), ivec3(3, 4, 4));  // ceil((n - 1) / B)
    const ivec3 B = g.brickVoxels(), d = s.geometry.dims;
    expectExactRanges(s, g);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 4000; ++n) {
        const dvec3 tc{u(rng), u(rng), u(rng)};
        const std::size_t f = std::size_t(n % 2);
        const ivec3 b = glm::clamp(ivec3(glm::floor((tc * dvec3(d) - 0.5) / dvec3(B))), ivec3(0), g.bricks() - 1);
        const std::size_t k = (std::size_t(b.z) * g.bricks().y + b.y) * g.bricks().x + b.x;
        const double v = trilinear(s, f, tc);
        EXPECT_GE(v, g.lo(f, k) - 1e-6) << "tc " << tc.x << " " << tc.y << " " << tc.z;
        EXPECT_LE(v, g.hi(f, k) + 1e-6) << "tc " << tc.x << " " << tc.y << " " << tc.z;
    }
}

}  // namespace

TEST(BrickGrid, RangesAreExactAndBoundEveryTrilinearSampleUInt8) { checkBounds<std::uint8_t>(ScalarType::UInt8); }
TEST(BrickGrid, RangesAreExactAndBoundEveryTrilinearSampleInt16) { checkBounds<std::int16_t>(ScalarType::Int16); }
TEST(BrickGrid, RangesAreExactAndBoundEveryTrilinearSampleUInt16) { checkBounds<std::uint16_t>(ScalarType::UInt16); }
TEST(BrickGrid, RangesAreExactAndBoundEveryTrilinearSampleFloat) { checkBounds<float>(ScalarType::Float32); }

// Full 8-voxel bricks over several brick rows and slabs, partial at every far edge; frame by
// frame (the progressive upload's addFrame) equals the whole sequence's build.
TEST(BrickGrid, FullBricksAreExactAndFrameByFrameEqualsTheWholeBuild) {
    const VolumeSequence s = randomSequence<std::uint16_t>(ScalarType::UInt16, {37, 26, 19}, {1.0, 1.0, 1.0}, 5);
    const BrickGrid whole = BrickGrid::build(s);
    ASSERT_EQ(whole.brickVoxels(), ivec3(8, 8, 8));
    ASSERT_EQ(whole.bricks(), ivec3(5, 4, 3));
    expectExactRanges(s, whole);
    BrickGrid arriving = BrickGrid::shaped(s);
    EXPECT_EQ(arriving.framesWithBounds(), 0u);
    for (std::size_t f : {std::size_t(1), std::size_t(0)}) arriving.addFrame(s, f);
    EXPECT_EQ(arriving.framesWithBounds(), 2u);
    for (std::size_t f = 0; f < s.frameCount(); ++f)
        for (std::size_t b = 0; b < whole.bricksPerFrame(); ++b) {
            EXPECT_EQ(arriving.lo(f, b), whole.lo(f, b));
            EXPECT_EQ(arriving.hi(f, b), whole.hi(f, b));
        }
}

// NaN voxels never widen a range, wherever they lie in a brick; a brick of NaN only is empty.
TEST(BrickGrid, NaNVoxelsAreLeftOutOfTheRanges) {
    VolumeSequence s = randomSequence<float>(ScalarType::Float32, {20, 12, 11}, {1.0, 1.0, 1.0}, 9);
    auto bytes = std::make_shared<std::vector<std::byte>>(*s.frames[0]);
    auto* v = reinterpret_cast<float*>(bytes->data());
    const ivec3 d = s.geometry.dims;
    for (std::size_t i = 0; i < s.geometry.voxelCount(); i += 7) v[i] = std::numeric_limits<float>::quiet_NaN();
    // Brick (0, 0, 0) spans voxels [0, 8] along each axis: all NaN.
    for (int z = 0; z <= 8; ++z)
        for (int y = 0; y <= 8; ++y)
            for (int x = 0; x <= 8; ++x) v[(std::size_t(z) * d.y + y) * d.x + x] = std::numeric_limits<float>::quiet_NaN();
    s.frames[0] = bytes;
    const BrickGrid g = BrickGrid::build(s);
    ASSERT_EQ(g.brickVoxels(), ivec3(8, 8, 8));
    EXPECT_GT(g.lo(0, 0), g.hi(0, 0));
    expectExactRanges(s, g);
}

TEST(BrickGrid, OccupiedBoxHoldsTheOnlyBrightVoxel) {
    VolumeSequence s;
    s.geometry.dims = {20, 20, 20};
    s.geometry.spacing = {1.0, 1.0, 1.0};
    s.scalarType = ScalarType::UInt8;
    auto bytes = std::make_shared<std::vector<std::byte>>(s.geometry.voxelCount(), std::byte{0});
    const ivec3 bright{13, 5, 9};
    (*bytes)[(std::size_t(bright.z) * 20 + bright.y) * 20 + bright.x] = std::byte{200};
    s.frames = {bytes, std::make_shared<std::vector<std::byte>>(s.geometry.voxelCount(), std::byte{0})};
    s.framePhases = {0.0, 0.5};
    const BrickGrid g = BrickGrid::build(s);
    fusion::TransferFunction tf = fusion::TransferFunction::grayscaleRamp(0.0, 255.0);
    fusion::VolumeLayer layer;
    layer.sequence = std::make_shared<VolumeSequence>(s);
    layer.transferFunction = tf;
    const auto occupancy = g.occupancy(fusion::transferFromTexel(layer), tf.marchTable(1.0, 0.5));
    const auto boxes = g.occupiedBoxes(occupancy);
    ASSERT_EQ(boxes.size(), 2u);
    EXPECT_TRUE(boxes[1].empty()) << "an all-zero frame has no occupied brick";
    ASSERT_FALSE(boxes[0].empty());
    // Voxel 13 along x (8 voxels a brick) is the shared end of brick 1 ([8, 16]) only; 5 of
    // brick 0 ([0, 8]); 9 of brick 1 ([8, 16]).
    EXPECT_EQ(boxes[0].lo, ivec3(1, 0, 1));
    EXPECT_EQ(boxes[0].hi, ivec3(1, 0, 1));
    const auto [lo, hi] = g.textureBox(boxes[0]);
    const dvec3 centre = (dvec3(bright) + 0.5) / 20.0;
    for (int a = 0; a < 3; ++a) {
        EXPECT_LT(lo[a], centre[a]);
        EXPECT_GT(hi[a], centre[a]);
    }
    EXPECT_DOUBLE_EQ(lo.x, 8.5 / 20.0);  // brick 1 starts at voxel centre 8
    EXPECT_DOUBLE_EQ(hi.x, 16.5 / 20.0);
    EXPECT_DOUBLE_EQ(lo.y, 0.0);  // the first brick reaches the texture's edge
}
