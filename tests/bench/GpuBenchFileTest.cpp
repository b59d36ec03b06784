// phasecast-gpu bench FILE on llvmpipe: a small beating NIfTI cine (written by the tests' own
// NIfTI writer, independent of the reader) is benched in the scene `phasecast render FILE` draws
// (apps/SceneLoading's loadScene, here in the test), and every mode reports the volume samples
// that the CPU reference ray caster takes in that scene, view and step, phase by phase (with
// empty-space skipping off, where the GPU's count must reproduce the reference's). And the
// binary stays lean: OpenCV is not in its ldd closure (a CTest beside this one, in CMakeLists).
#include "SceneLoading.h"
#include "fusion/SceneFrame.h"
#include "render/reference/CpuRayCaster.h"
#include "support/RunCommand.h"
#include "support/SyntheticVolumes.h"
#include "support/TestData.h"
#include "support/TestNifti.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <numbers>

namespace phasecast {
namespace {

constexpr ivec2 Size{48, 36};

// Thick oblique slices (the short-axis stack branch of the default camera), a ball whose radius
// beats with the phase.
std::filesystem::path writeBeatingCine(const std::filesystem::path& dir) {
    fusion::VolumeGeometry g;
    g.dims = {24, 20, 6};
    g.spacing = {2.0, 2.0, 7.0};
    g.direction = dmat3(glm::rotate(dmat4(1.0), glm::radians(24.0), glm::normalize(dvec3(0.4, 1.0, 0.2))));
    g.origin = -g.direction * (dvec3(g.dims - 1) * g.spacing * 0.5);
    const auto seq = test::sampleOnGrid(g, 4, [](const dvec3& p, double phase) {
        const double r = 12.0 + 5.0 * std::sin(2.0 * std::numbers::pi * phase);
        return test::ball(dvec3(1.0, -2.0, 3.0), r)(p, phase);
    });
    const std::filesystem::path file = dir / "beating_4d.nii";
    std::ofstream(file, std::ios::binary) << test::niftiBytes(*seq);
    return file;
}

using test::CommandResult;
using test::runCommand;
using BenchRun = CommandResult;

BenchRun runGpuBench(const std::string& arguments) { return runCommand(PHASECAST_GPU_BINARY, "bench " + arguments); }

// The reference's samples at a phase of the scene phasecast render would draw, marched as the
// bench marches it (half-voxel step, no empty-space skipping).
std::uint64_t referenceSamples(const std::filesystem::path& file, double phase) {
    fusion::Scene scene = app::loadScene(file);
    scene.render.stepScale = 0.5;
    scene.render.skipEmptySpace = false;
    std::uint64_t samples = 0;
    render::reference::renderReference(scene, fusion::frameAt(scene, phase), Size, &samples);
    return samples;
}

TEST(GpuBenchFile, ModesCountTheReferenceSamplesOfTheRenderScene) {
    const auto dir = test::scratchDir("gpu-bench-file");
    const auto file = writeBeatingCine(dir);
    const auto json = dir / "bench.json";
    const BenchRun run = runGpuBench("'" + file.string() + "' --size 48x36 --frames 10 --step 0.5 --no-skip "
                                "--modes static,beating,reupload --json '" + json.string() + "'");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("beating_4d.nii: 24x20x6 x 4 phases uint16"), std::string::npos) << run.output;
    const nlohmann::json report = nlohmann::json::parse(std::ifstream(json));
    EXPECT_EQ(report["input"], "beating_4d.nii: 24x20x6 x 4 phases uint16");

    const fusion::Scene scene = app::loadScene(file);
    const std::vector<double>& phases = scene.volumes[0].sequence->framePhases;
    ASSERT_EQ(phases.size(), 4u);
    const double still = double(referenceSamples(file, 0.0));
    double cycle = 0.0;
    for (double phi : phases) cycle += double(referenceSamples(file, phi)) / double(phases.size());
    EXPECT_GT(still, 1000.0);
    EXPECT_NE(still, cycle) << "the ball beats: the phases' samples differ";
    // The same ray lattice and termination as the reference; a float-vs-double difference in
    // where a ray's opacity crosses 0.99 may end a few rays one sample apart.
    const auto near = [](double gpu, double ref) { return std::abs(gpu - ref) <= 1e-4 * ref + 2.0; };
    const double staticSamples = report["modes"]["static"]["countedSamples"].get<double>();
    EXPECT_PRED2(near, staticSamples, still);
    for (const char* mode : {"beating", "reupload"})
        EXPECT_PRED2(near, report["modes"][mode]["countedSamples"].get<double>(), cycle) << mode;
}

TEST(GpuBenchFile, SkippingOnlyRemovesSamples) {
    const auto dir = test::scratchDir("gpu-bench-file-skip");
    const auto file = writeBeatingCine(dir);
    const auto json = dir / "bench.json";
    const BenchRun run = runGpuBench("'" + file.string() + "' --size 48x36 --frames 10 --modes static --json '" + json.string() + "'");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json report = nlohmann::json::parse(std::ifstream(json));
    const double skipped = report["modes"]["static"]["countedSamples"].get<double>();
    EXPECT_GT(skipped, 0.0);
    EXPECT_LE(skipped, double(referenceSamples(file, 0.0)));
}

// The march's variants the bench measures on a GPU: one sample an iteration counts what two do;
// --tiles times each work-group shape into its own JSON; the report says how textures are
// reached (llvmpipe has no bindless handles); bad shapes and --without-mr alone are usage errors.
TEST(GpuBenchFile, MarchVariantsAndTilesAreBenchedAndReported) {
    const auto dir = test::scratchDir("gpu-bench-file-variants");
    const auto file = writeBeatingCine(dir);
    const auto paired = dir / "paired.json", single = dir / "single.json", tiles = dir / "tiles.json";
    const std::string common = "'" + file.string() + "' --size 48x36 --frames 10 --modes static,beating --json ";
    ASSERT_EQ(runGpuBench(common + "'" + paired.string() + "'").exitCode, 0);
    ASSERT_EQ(runGpuBench(common + "'" + single.string() + "' --single-step").exitCode, 0);
    const nlohmann::json a = nlohmann::json::parse(std::ifstream(paired)), b = nlohmann::json::parse(std::ifstream(single));
    EXPECT_EQ(a["textureAccess"], "texture units");
    for (const char* mode : {"static", "beating"})
        EXPECT_EQ(a["modes"][mode]["countedSamples"], b["modes"][mode]["countedSamples"]) << mode;

    const BenchRun run = runGpuBench("'" + file.string() + "' --size 48x36 --frames 10 --tiles 8x8,32x2,5x7 --json '" +
                                     tiles.string() + "'");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json t = nlohmann::json::parse(std::ifstream(tiles));
    ASSERT_EQ(t["tiles"].size(), 3u);
    EXPECT_EQ(t["tiles"][1]["tile"], nlohmann::json::array({32, 2}));
    for (const auto& e : t["tiles"]) EXPECT_GT(e["medianWallMs"].get<double>(), 0.0);

    EXPECT_EQ(runGpuBench("'" + file.string() + "' --tiles 64x64").exitCode, 2) << "more than 1024 invocations";
    EXPECT_EQ(runGpuBench("'" + file.string() + "' --tiles 8").exitCode, 2);
    EXPECT_EQ(runGpuBench("--without-mr --size 16x16 --frames 10").exitCode, 2) << "--without-mr needs --fused";
}

TEST(GpuBenchFile, BadFileIsExit3AndTheFusedPhantomIsNotForAFile) {
    const auto dir = test::scratchDir("gpu-bench-file-bad");
    const auto bad = dir / "broken.nii";
    std::ofstream(bad, std::ios::binary) << std::string(100, 'x');
    const BenchRun broken = runGpuBench("'" + bad.string() + "' --size 16x16 --frames 10");
    EXPECT_EQ(broken.exitCode, 3) << broken.output;
    EXPECT_NE(broken.output.find("broken.nii"), std::string::npos) << broken.output;
    EXPECT_EQ(runGpuBench("'" + (dir / "missing.nii.gz").string() + "'").exitCode, 3);
    EXPECT_EQ(runGpuBench("'" + (dir / "clip.mp4").string() + "'").exitCode, 3) << "videos need the full build";
    EXPECT_EQ(runGpuBench("'" + bad.string() + "' --fused").exitCode, 2);
    EXPECT_EQ(runGpuBench("'" + bad.string() + "' --volume 32").exitCode, 2);
}

}  // namespace
}  // namespace phasecast
