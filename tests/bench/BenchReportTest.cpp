// The benchmark's anchors on llvmpipe: the fetch ceiling is a finite positive rate; every mode
// reports the samples the shader counted, within the no-termination estimate of the same view,
// and samples/s and the fraction of the ceiling in the JSON follow from the timings.
#include "support/GlFixture.h"

#include "bench/BenchScenes.h"
#include "bench/Benchmark.h"
#include "bench/FetchCeiling.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phasecast::bench {
namespace {

class BenchReportTest : public test::GlTest {};

TEST_F(BenchReportTest, CeilingIsAPositiveRate) {
    const FetchCeiling c = measureFetchCeiling({64, 64}, 10, 32);
    EXPECT_EQ(c.samplesPerInvocation, 32);
    EXPECT_GT(c.medianWallMs, 0.0);
    EXPECT_TRUE(std::isfinite(c.samplesPerSecond()));
    EXPECT_GT(c.samplesPerSecond(), 1e6);  // llvmpipe on one core fetches tens of millions a second
}

TEST_F(BenchReportTest, ModesCarryCountedSamplesAndTheCeilingFraction) {
    fusion::Scene scene = phantomMrScene(32, 4);
    // Reupload marches without empty-space skipping (it has no per-frame bricks): compare the
    // counts of beating and reupload on the same full march.
    scene.render.skipEmptySpace = false;
    BenchOptions o;
    o.size = {64, 48};
    o.frames = 10;
    o.warmup = 2;
    o.ceiling = true;
    const BenchReport report = runBenchmark(scene, o);
    ASSERT_EQ(report.modes.size(), BenchOptions{}.modes.size());
    ASSERT_TRUE(report.ceiling);
    const nlohmann::json j = report.toJson();
    for (const ModeResult& m : report.modes) {
        // Early termination only removes samples: never more than the rays' lengths allow
        // (1 % for the estimate's every-4th-pixel sampling), and the phantom is not empty.
        EXPECT_GT(m.countedSamples, 0.05 * report.samplesPerFrame) << m.mode;
        EXPECT_LE(m.countedSamples, 1.01 * report.samplesPerFrame + 64 * 48) << m.mode;
        const nlohmann::json& e = j["modes"][m.mode];
        EXPECT_DOUBLE_EQ(e["countedSamples"].get<double>(), m.countedSamples);
        EXPECT_DOUBLE_EQ(e["visibleSamples"].get<double>(), m.visibleSamples);
        EXPECT_DOUBLE_EQ(e["brickVisits"].get<double>(), m.brickVisits);
        EXPECT_GT(m.visibleSamples, 0.0) << m.mode;
        EXPECT_LE(m.visibleSamples, m.countedSamples) << m.mode;
        EXPECT_DOUBLE_EQ(e["volumeFetches"].get<double>(), m.volumeFetches);
        EXPECT_GT(m.volumeFetches, 0.0) << m.mode;
        EXPECT_EQ(m.brickVisits, 0.0) << m.mode << ": this scene marches without skipping";
        EXPECT_NEAR(e["gSamplesPerSecond"].get<double>(), m.countedSamples / (m.medianGpuMs * 1e-3) * 1e-9, 1e-12);
        const double fraction = m.samplesPerSecond() / report.ceiling->samplesPerSecond();
        EXPECT_NEAR(e["fractionOfCeiling"].get<double>(), fraction, 1e-12);
    }
    // Static marches one phase; beating and reupload the same phases from the same data.
    EXPECT_DOUBLE_EQ(report.modes[1].countedSamples, report.modes[2].countedSamples);
    EXPECT_GT(j["ceiling"]["gSamplesPerSecond"].get<double>(), 0.0);
}

}  // namespace
}  // namespace phasecast::bench
