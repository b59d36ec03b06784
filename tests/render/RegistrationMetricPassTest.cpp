// The MIND-SSC registration metric on the GPU (render/RegistrationMetricPass) against the CPU
// reference (FixedVolume::resample + mindSscSimilarity, with the overlap registerFrame uses) at
// several poses: on a synthetic pair (a phantom MR and an inverted-contrast, textured "ultrasound"
// over a ball-shaped sector, on another grid; a 3D level and a plane) and on the real RESECT
// case 24 pair at its coarse level (skipped without the data). The two differ by float against
// double arithmetic and by the texture unit's filtering: on llvmpipe they agree to 1e-7;
// kTolerance allows for the 8-bit filter weights of some GPUs' texture units (NVIDIA's).
#include "support/GlFixture.h"
#include "support/SyntheticVolumes.h"
#include "support/TestData.h"

#include "fusion/Phantom.h"
#include "fusion/registration/IntensityRegistration.h"
#include "fusion/registration/MindEvaluator.h"
#include "fusion/registration/RealPairTrials.h"
#include "io/VolumeFileReader.h"
#include "render/RegistrationMetricPass.h"

#include <chrono>
#include <cmath>

using namespace phasecast;

namespace {

// The metric is in [0, 1]; over the poses below it moves by 0.01-0.1.
constexpr double kTolerance = 1e-3;

struct Values {
    double metric = 0.0, overlap = 0.0;
};

Values cpuMetric(const fusion::FixedVolume& fixed, const fusion::MovingGrid& grid, const std::vector<float>& us, int channels,
                 const dmat4& pose) {
    fusion::MetricSamples s;
    fixed.resample(grid, pose, s);
    std::size_t masked = 0, both = 0;
    for (std::size_t i = 0; i < s.size(); ++i) masked += s.mask[i] != 0, both += s.counts(i);
    return {fusion::mindSscSimilarity(s, us, channels), masked ? double(both) / double(masked) : 0.0};
}

// Compares the two at each pose; returns the spread of the GPU's values over the poses.
double expectAgreement(const fusion::FixedVolume& fixed, const fusion::MovingGrid& grid, const std::vector<dmat4>& poses,
                       const char* what) {
    int channels = 0;
    const std::vector<float> us = fusion::mindSscDescriptors(grid.values, grid.mask, grid.dims, {}, &channels);
    render::RegistrationMetricPass pass;
    pass.setLevel(fixed, grid, us, channels);
    fusion::CpuMindEvaluator cpu;  // registerFrame's CPU evaluator: the reference exactly
    cpu.setLevel(fixed, grid, us, channels);
    double lowest = INFINITY, highest = -INFINITY;
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const Values c = cpuMetric(fixed, grid, us, channels, poses[k]);
        double overlap = 0.0;
        EXPECT_EQ(cpu.similarity(poses[k], &overlap), c.metric) << what << " pose " << k;
        EXPECT_EQ(overlap, c.overlap) << what << " pose " << k;
        const auto t0 = std::chrono::steady_clock::now();
        const double g = pass.similarity(poses[k], &overlap);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        std::printf("[ METRIC   ] %s pose %zu: CPU %.6f GPU %.6f (diff %.1e), overlap %.4f / %.4f, %.1f ms GPU\n", what, k, c.metric, g,
                    g - c.metric, c.overlap, overlap, ms);
        EXPECT_NEAR(g, c.metric, kTolerance) << what << " pose " << k;
        EXPECT_NEAR(overlap, c.overlap, 1e-3) << what << " pose " << k;
        lowest = std::min(lowest, g), highest = std::max(highest, g);
    }
    return highest - lowest;
}

dmat4 turned(const dvec3& centre, double degrees, const dvec3& axis, const dvec3& shift) {
    return glm::translate(dmat4(1.0), centre + shift) * glm::rotate(dmat4(1.0), glm::radians(degrees), glm::normalize(axis)) *
           glm::translate(dmat4(1.0), -centre);
}

struct SyntheticPair {
    std::shared_ptr<fusion::VolumeSequence> mr, us;
    std::vector<std::uint8_t> sector;
    dvec3 centre{2.0, -3.0, 1.0};
};

SyntheticPair syntheticPair() {
    SyntheticPair p;
    fusion::VolumeGeometry g;
    g.dims = {44, 40, 36};
    g.spacing = {1.6, 1.5, 1.7};
    g.origin = p.centre - 0.5 * dvec3(g.dims - 1) * g.spacing;
    p.mr = test::sampleOnGrid(g, 1, fusion::phantomIntensity);
    fusion::VolumeGeometry u;
    u.dims = {36, 32, 30};
    u.spacing = {1.0, 1.1, 1.0};
    u.direction = dmat3(glm::rotate(dmat4(1.0), glm::radians(20.0), glm::normalize(dvec3(1.0, 0.4, 0.2))));
    u.origin = p.centre - u.direction * (0.5 * dvec3(u.dims - 1) * u.spacing);
    // Inverted, non-linear contrast with a texture of its own: what MIND is for.
    p.us = test::sampleOnGrid(u, 1, [](const dvec3& w, double) {
        const double m = fusion::phantomIntensity(w, 0.0);
        return 0.9 - 0.6 * m * m + 0.05 * std::sin(w.x / 2.0) * std::cos(w.y / 3.0);
    });
    const dmat4 worldFromIndex = u.worldFromIndex();
    p.sector.resize(u.voxelCount());
    for (std::size_t i = 0; i < p.sector.size(); ++i) {
        const ivec3 idx(int(i % u.dims.x), int(i / u.dims.x % u.dims.y), int(i / (std::size_t(u.dims.x) * u.dims.y)));
        p.sector[i] = glm::length(transformPoint(worldFromIndex, dvec3(idx)) - p.centre) < 16.0;
    }
    return p;
}

class RegistrationMetricPassTest : public test::GlTest {};

}  // namespace

TEST_F(RegistrationMetricPassTest, GpuMindEqualsCpuOnASyntheticVolumeAtSeveralPoses) {
    const SyntheticPair p = syntheticPair();
    const fusion::FixedVolume fixed(*p.mr, 0, false);
    fusion::PyramidOptions pyramid;
    pyramid.gaussian = true;
    pyramid.supportErosionMm = 1.0;
    const std::vector<dmat4> poses{dmat4(1.0), turned(p.centre, 0.0, {0, 0, 1}, {1.3, -0.7, 0.4}),
                                   turned(p.centre, 4.0, {0.2, 1.0, 0.3}, {0.0, 0.0, 0.0}),
                                   turned(p.centre, 7.0, {1.0, 0.0, 0.5}, {-2.1, 1.4, 2.6}),
                                   // Partly outside the MR: the overlap below 1.
                                   turned(p.centre, 3.0, {0.0, 1.0, 0.0}, {0.0, 0.0, 20.0})};
    for (const int factor : {1, 2}) {
        const fusion::MovingGrid grid = fusion::movingGrid(*p.us, 0, p.us->geometry.worldFromIndex(), p.sector, factor, pyramid);
        // The poses move the metric by far more than the tolerance: a GPU metric that ignored
        // the pose could not pass.
        EXPECT_GT(expectAgreement(fixed, grid, poses, factor == 1 ? "synthetic 3D, full grid" : "synthetic 3D, factor 2"),
                  20 * kTolerance);
    }
}

TEST_F(RegistrationMetricPassTest, GpuMindEqualsCpuOnAPlane) {
    const SyntheticPair p = syntheticPair();
    const fusion::FixedVolume fixed(*p.mr, 0, false);
    // One slice of the ultrasound as a plane frame, with its own sector.
    auto plane = std::make_shared<fusion::VolumeSequence>(*p.us);
    const fusion::VolumeGeometry& u = p.us->geometry;
    const std::size_t sliceVoxels = std::size_t(u.dims.x) * u.dims.y, bytes = sliceVoxels * 2, z = std::size_t(u.dims.z / 2);
    plane->geometry.dims.z = 1;
    plane->geometry.origin = transformPoint(u.worldFromIndex(), dvec3(0.0, 0.0, double(z)));
    auto data = std::make_shared<std::vector<std::byte>>(p.us->frames[0]->begin() + std::ptrdiff_t(z * bytes),
                                                          p.us->frames[0]->begin() + std::ptrdiff_t((z + 1) * bytes));
    plane->frames = {data};
    const std::vector<std::uint8_t> sector(p.sector.begin() + std::ptrdiff_t(z * sliceVoxels),
                                           p.sector.begin() + std::ptrdiff_t((z + 1) * sliceVoxels));
    fusion::PyramidOptions pyramid;
    pyramid.gaussian = true;
    const fusion::MovingGrid grid = fusion::movingGrid(*plane, 0, plane->geometry.worldFromIndex(), sector, 1, pyramid);
    ASSERT_EQ(grid.dims.z, 1);
    expectAgreement(fixed, grid,
                    {dmat4(1.0), turned(p.centre, 5.0, {0.0, 0.0, 1.0}, {1.2, 0.8, 0.0}),
                     turned(p.centre, 6.0, {1.0, 0.3, 0.0}, {0.0, -1.5, 1.1})},
                    "synthetic plane");
}

TEST_F(RegistrationMetricPassTest, GpuMindEqualsCpuOnTheRealPairAtItsCoarseLevel) {
    PHASECAST_REQUIRE_DATA("mr-us-brain-resect/Case24-US.nii.gz");
    const auto dir = test::dataDir() / "mr-us-brain-resect";
    const fusion::VolumeSequence mr = io::readVolumeFile(dir / "Case24-T1.nii.gz");
    const fusion::VolumeSequence us = io::readVolumeFile(dir / "Case24-US.nii.gz");
    const double spacing = std::min({us.geometry.spacing.x, us.geometry.spacing.y, us.geometry.spacing.z});
    const fusion::IntensityRegistrationOptions o = fusion::realUltrasoundOptions(fusion::RegistrationMetric::Mind, spacing, true);
    const fusion::FixedVolume fixed(mr, 0, false);
    const fusion::MovingFrame volume = fusion::ultrasoundVolumeFrame(us);
    const fusion::MovingGrid grid = fusion::movingGrid(us, 0, volume.modalityFromIndex, volume.sector, o.levels.front(), o.pyramid);
    const auto [lo, hi] = us.geometry.worldBounds();
    const dvec3 c = 0.5 * (lo + hi);
    expectAgreement(fixed, grid,
                    {dmat4(1.0), turned(c, 0.0, {0, 0, 1}, {2.0, -1.0, 0.5}), turned(c, 5.0, {0.3, 1.0, 0.2}, {0.0, 1.0, -3.0})},
                    "RESECT case 24, coarse level");
}

TEST_F(RegistrationMetricPassTest, RegisterFrameWithTheGpuMetricEndsWhereTheCpuMetricDoes) {
    // registerFrame's use of an evaluator (a level set per pyramid level, the metric before and
    // after on the finest): the same plane from the same start, once with the GPU pass and once
    // with the CPU evaluator, must end at the same optimum. The optimiser sees values 1e-7
    // apart, enough for BOBYQA's paths to part (66 against 69 evaluations on llvmpipe) and to stop
    // 0.09 mm apart in the optimum's flat top: 0.2 mm allows that, a fifth of the 1 mm target.
    const SyntheticPair p = syntheticPair();
    const fusion::FixedVolume fixed(*p.mr, 0, false);
    auto plane = std::make_shared<fusion::VolumeSequence>(*p.us);
    const fusion::VolumeGeometry& u = p.us->geometry;
    const std::size_t sliceVoxels = std::size_t(u.dims.x) * u.dims.y, bytes = sliceVoxels * 2, z = std::size_t(u.dims.z / 2);
    plane->geometry.dims.z = 1;
    plane->geometry.origin = transformPoint(u.worldFromIndex(), dvec3(0.0, 0.0, double(z)));
    plane->frames = {std::make_shared<std::vector<std::byte>>(p.us->frames[0]->begin() + std::ptrdiff_t(z * bytes),
                                                               p.us->frames[0]->begin() + std::ptrdiff_t((z + 1) * bytes))};
    fusion::MovingFrame moving;
    moving.images = plane.get();
    moving.modalityFromIndex = plane->geometry.worldFromIndex();
    moving.sector.assign(p.sector.begin() + std::ptrdiff_t(z * sliceVoxels), p.sector.begin() + std::ptrdiff_t((z + 1) * sliceVoxels));
    fusion::IntensityRegistrationOptions o = fusion::realUltrasoundOptions(fusion::RegistrationMetric::Mind, 1.0, false);
    o.coarseStartMm = o.coarseStartDegrees = 0.0;
    o.evaluationsPerLevel = 150;
    const dmat4 start = turned(p.centre, 3.0, {0.0, 0.0, 1.0}, {1.5, -1.0, 0.0});
    render::RegistrationMetricPass pass;
    fusion::CpuMindEvaluator cpu;
    o.evaluator = &pass;
    const fusion::IntensityRegistrationResult g = fusion::registerFrame(fixed, moving, start, o);
    o.evaluator = &cpu;
    const fusion::IntensityRegistrationResult c = fusion::registerFrame(fixed, moving, start, o);
    std::vector<dvec3> points;
    for (int y = 0; y < u.dims.y; y += 4)
        for (int x = 0; x < u.dims.x; x += 4) points.push_back(transformPoint(moving.modalityFromIndex, dvec3(x, y, 0)));
    const double apart = fusion::poseDifference(g.referenceFromModality, c.referenceFromModality, points).rmsMm;
    const double moved = fusion::poseDifference(g.referenceFromModality, start, points).rmsMm;
    std::printf("[ REGISTER ] plane: GPU %d evaluations, metric %.5f -> %.5f; CPU %d, %.5f -> %.5f; %.4f mm apart, moved %.2f mm\n",
                g.evaluations, g.metricBefore, g.metricAfter, c.evaluations, c.metricBefore, c.metricAfter, apart, moved);
    EXPECT_NEAR(g.metricBefore, c.metricBefore, kTolerance);
    EXPECT_NEAR(g.metricAfter, c.metricAfter, kTolerance);
    EXPECT_GT(g.metricAfter, g.metricBefore);
    EXPECT_GT(moved, 0.1);  // it did register, not stay at the start
    EXPECT_LT(apart, 0.2);
}
