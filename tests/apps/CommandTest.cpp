// The command's own behaviour: usage errors, the phantom round trip, render numbering, progress
// into a pipe as whole lines, info.
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "io/video/PngWriter.h"
#include "io/VolumeReader.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iterator>

using namespace phasecast;
using test::quoted;

TEST(Command, UsageErrorsExitWithTwo) {
    EXPECT_EQ(test::runPhasecast("render").exitCode, 2);  // --out missing
    EXPECT_EQ(test::runPhasecast("frobnicate").exitCode, 2);
    const auto dir = test::scratchDir("usage");
    EXPECT_EQ(test::runPhasecast("render --out " + quoted(dir.string()) + " --size 12by3").exitCode, 2);
    EXPECT_EQ(test::runPhasecast("render --out " + quoted(dir.string()) + " --phases 99").exitCode, 2);
}

// A movie name of a kind phasecast does not write is a mistake on the command line (exit 2),
// found before anything is read or rendered, and the message names the kinds it writes.
TEST(Command, AMovieOfAnUnknownKindIsAUsageError) {
    const auto dir = test::scratchDir("usage-movie");
    const auto r = test::runPhasecast("render --movie " + quoted((dir / "o.gif").string()));
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find(".mp4 or .avi"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("o.gif"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.gif"));
}

TEST(Command, PhantomWritesA4DNiftiThatReadsBack) {
    const auto dir = test::scratchDir("phantom");
    const auto r = test::runPhasecast("phantom --out " + quoted(dir.string()) + " --size 32 --phases 5");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fusion::VolumeSequence s = io::readVolumeSequence(dir / "mr.nii.gz");
    EXPECT_EQ(s.frameCount(), 5u);
    EXPECT_EQ(s.geometry.dims, ivec3(32));
    EXPECT_EQ(s.scalarType, fusion::ScalarType::UInt16);
    EXPECT_NEAR(s.geometry.spacing.x, 5.0, 1e-4);  // 160 mm over 32 voxels
    // The same voxel centre in LPS as the in-memory phantom: origin at -80 + 2.5 mm.
    EXPECT_NEAR(s.geometry.origin.x, -77.5, 1e-3);
    EXPECT_NEAR(s.geometry.origin.y, -77.5, 1e-3);
    EXPECT_NEAR(s.geometry.origin.z, -77.5, 1e-3);
    // Writing again without --overwrite refuses, with exit code 5 (output not written), and
    // keeps the file.
    const auto again = test::runPhasecast("phantom --out " + quoted(dir.string()) + " --size 32 --phases 5");
    EXPECT_EQ(again.exitCode, 5) << again.output;
    EXPECT_NE(again.output.find("exists"), std::string::npos);
}

TEST(Command, RenderNumbersPicturesByReferenceFrame) {
    const auto dir = test::scratchDir("render-numbering");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted(dir.string()) + " --size 32 --phases 12").exitCode, 0);
    const auto out = dir / "pictures";
    const auto r = test::runPhasecast("render " + quoted((dir / "mr.nii.gz").string()) + " --out " +
                                      quoted(out.string()) + " --size 64x48 --phases 2,5-6 --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* name : {"phase_002.png", "phase_005.png", "phase_006.png"}) {
        ASSERT_TRUE(std::filesystem::exists(out / name)) << name;
        const fusion::RgbaImage image = io::readPng(out / name);
        EXPECT_EQ(image.width, 64);
        EXPECT_EQ(image.height, 48);
    }
    EXPECT_FALSE(std::filesystem::exists(out / "phase_000.png"));
    // Existing pictures are not replaced unless asked.
    EXPECT_EQ(test::runPhasecast("render " + quoted((dir / "mr.nii.gz").string()) + " --out " + quoted(out.string()) +
                                 " --size 64x48 --phases 2 --quiet").exitCode, 5);
}

// Progress written to a pipe (a log file, a SLURM job's output) is whole lines: each stage and
// each tenth of it, no carriage returns that would make one long line of the log.
TEST(Command, ProgressIntoAPipeIsWholeLines) {
    const auto dir = test::scratchDir("progress-lines");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted(dir.string()) + " --size 32 --phases 12").exitCode, 0);
    const auto r = test::runPhasecast("render " + quoted((dir / "mr.nii.gz").string()) + " --out " +
                                      quoted((dir / "pictures").string()) + " --size 32x32 --phases 0-11");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find('\r'), std::string::npos) << r.output;
    std::size_t lines = 0, percentLines = 0, done = 0;
    for (std::size_t start = 0; start < r.output.size();) {
        const std::size_t end = std::min(r.output.find('\n', start), r.output.size());
        const std::string line = r.output.substr(start, end - start);
        ++lines;
        if (line.size() >= 4 && line.compare(line.size() - 1, 1, "%") == 0) ++percentLines;
        if (line.find("100%") != std::string::npos) ++done;
        start = end + 1;
    }
    EXPECT_GE(percentLines, 2u) << "stages report their progress: " << r.output;
    EXPECT_GE(done, 1u) << "a stage that ends says 100 %: " << r.output;
    EXPECT_LE(percentLines, 11u * 6u) << "a line a tenth, not one an update: " << r.output;
}

TEST(Command, InfoJsonDescribesGeometryAndPhases) {
    const auto dir = test::scratchDir("info");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted(dir.string()) + " --size 16 --phases 4").exitCode, 0);
    const auto r = test::runPhasecast("info --json " + quoted((dir / "mr.nii.gz").string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output.substr(r.output.find('[')));
    ASSERT_EQ(j.size(), 1u);
    EXPECT_EQ(j[0]["frames"], 4);
    EXPECT_EQ(j[0]["dims"], nlohmann::json({16, 16, 16}));
    EXPECT_EQ(j[0]["framePhases"], nlohmann::json({0.0, 0.25, 0.5, 0.75}));
    // The phantom's 250 ms frames (one beat a second), read back from the NIfTI's pixdim[4].
    ASSERT_TRUE(j[0]["frameTimeMs"].is_number()) << r.output;
    EXPECT_NEAR(j[0]["frameTimeMs"].get<double>(), 250.0, 1e-6);
    EXPECT_EQ(j[0]["phaseSource"], "frame time in the file");
}

TEST(Command, HeadlessDemoWritesOnePicturePerPhase) {
    const auto dir = test::scratchDir("demo");
    const std::string cmd = "cd " + quoted(dir.string()) + " && env -u DISPLAY -u WAYLAND_DISPLAY " + PHASECAST_BINARY + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe)) output += buf;
    ASSERT_EQ(pclose(pipe), 0) << output;
    std::size_t pngs = 0;
    for (const auto& d : std::filesystem::directory_iterator(dir))
        for (const auto& f : std::filesystem::directory_iterator(d.path())) pngs += f.path().extension() == ".png";
    EXPECT_EQ(pngs, 20u) << output;
    EXPECT_NE(output.find("phasecast-demo-"), std::string::npos) << "the demo must say where the pictures went";
}

TEST(Command, LandmarksRecoverAKnownTransformAndWriteItForSlicer) {
    const auto dir = test::scratchDir("landmarks");
    const dmat4 truth = glm::translate(dmat4(1.0), dvec3(12.0, -7.5, 3.0)) *
                        glm::rotate(dmat4(1.0), glm::radians(17.0), glm::normalize(dvec3(0.2, 1.0, 0.4)));
    std::ofstream pairs(dir / "pairs.txt");
    pairs << "# MR x y z, US x y z\n";
    for (int i = 0; i < 10; ++i) {
        const dvec3 us(40.0 * std::sin(i * 1.7), 35.0 * std::cos(i * 2.3), 30.0 * std::sin(i * 0.9 + 1.0));
        const dvec3 mr = transformPoint(truth, us);
        pairs << mr.x << ", " << mr.y << ", " << mr.z << ", " << us.x << ", " << us.y << ", " << us.z << (i >= 7 ? " test" : "") << "\n";
    }
    pairs.close();
    const auto r = test::runPhasecast("landmarks " + quoted((dir / "pairs.txt").string()) + " --out " + quoted((dir / "t.tfm").string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("FRE 0.000 mm"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("TRE 0.000 mm over 3 held-out pairs"), std::string::npos) << r.output;
    std::ifstream tfm(dir / "t.tfm");
    const std::string text((std::istreambuf_iterator<char>(tfm)), {});
    EXPECT_NE(text.find("AffineTransform_double_3_3"), std::string::npos) << text;
    // A malformed pairs file is bad input, naming the line.
    std::ofstream(dir / "bad.txt") << "1 2 3 4 5 6\n1 2 3 4 five 6\n";
    const auto bad = test::runPhasecast("landmarks " + quoted((dir / "bad.txt").string()));
    EXPECT_EQ(bad.exitCode, 3);
    EXPECT_NE(bad.output.find("line 2"), std::string::npos) << bad.output;
}

TEST(Command, SimulateUsFromRealMrWritesPlanesAndAScene) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient007/patient007_4d.nii.gz");
    const auto dir = test::scratchDir("simulate-us");
    const auto r = test::runPhasecast("simulate-us " + quoted((test::dataDir() / "mr-4d-acdc/patient007/patient007_4d.nii.gz").string()) +
                                      " --out " + quoted(dir.string()) + " --no-speckle");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ASSERT_TRUE(std::filesystem::exists(dir / "scene.json"));
    const auto out = dir / "pictures";
    const auto rendered = test::runPhasecast("render " + quoted((dir / "scene.json").string()) + " --out " + quoted(out.string()) +
                                             " --size 64x64 --phases 0 --quiet");
    EXPECT_EQ(rendered.exitCode, 0) << rendered.output;
    EXPECT_TRUE(std::filesystem::exists(out / "phase_000.png"));
}
