// The viewer's progressive open under Xvfb (issue 10): a lone multi-frame .nii.gz is shown from
// frame 0 while the other frames are still being read, with their progress on screen, and once
// they are in every phase is drawn as a resident load draws it. Checked by the order of events,
// never by a timing: the file is two gzip members (the header and frame 0, then the rest), and
// a preloaded shim (ReadGateShim.c) holds the reader at the end of the first member until this
// test has read the viewer's `stats` line, printed after it drew its first frames. Every phase
// is then captured and compared with `phasecast render` of the same file, which writes the
// resident load's pictures byte for byte (ProgressiveLoadTest).
#include "support/GzipMember.h"
#include "support/ImageCompare.h"
#include "support/RunCommand.h"
#include "support/SyntheticVolumes.h"
#include "support/TestData.h"
#include "support/TestNifti.h"

#include "io/video/PngWriter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>

using namespace phasecast;
namespace fs = std::filesystem;

namespace {

constexpr int Phases = 6;
constexpr const char* Window = "96x96";

// A ball beating about the centre, Phases frames, as a .nii.gz of two members; returns the
// byte count of the first (header and frame 0).
std::size_t writeBeatingNifti(const fs::path& file, int side) {
    fusion::VolumeGeometry g;
    g.dims = ivec3(side);
    g.spacing = dvec3(2.0);
    g.origin = -dvec3(g.dims - 1) * g.spacing * 0.5;
    const auto seq = test::sampleOnGrid(g, Phases, [&](const dvec3& p, double phi) {
        const double r = side * 0.5 * (0.55 + 0.25 * std::cos(6.2832 * phi));
        return 0.1 + 0.8 * std::clamp((r - glm::length(p)) / 4.0 + 0.5, 0.0, 1.0);
    });
    const std::string bytes = test::niftiBytes(*seq);
    const std::size_t frame0End = 352 + seq->bytesPerFrame();  // NIfTI-1: vox_offset 352
    const std::string first = test::gzipMember(bytes.substr(0, frame0End)), rest = test::gzipMember(bytes.substr(frame0End));
    std::ofstream(file, std::ios::binary) << first << rest;
    return first.size();
}

std::map<std::string, std::string> statsFields(const std::string& line) {
    std::map<std::string, std::string> fields;
    std::istringstream words(line.substr(7));
    for (std::string w; words >> w;)
        if (const auto eq = w.find('='); eq != std::string::npos) fields[w.substr(0, eq)] = w.substr(eq + 1);
    return fields;
}

long field(const std::map<std::string, std::string>& f, const std::string& key) {
    const auto it = f.find(key);
    return it == f.end() ? -1 : std::stol(it->second);
}

// What the viewer printed, line by line, when run on `file` held by the gate after its first
// `firstMember` bytes until its first `stats` line has been read here.
struct GatedRun {
    std::vector<std::string> lines;
    std::string output;
    int status = -1;
};

GatedRun runGated(const fs::path& dir, const fs::path& file, std::size_t firstMember, const std::string& extraOptions) {
    const fs::path gate = dir / "gate-open";
    fs::remove(gate);
    // Two frames drawn and counted while only frame 0 can have been read, then every phase
    // captured (each capture waits for the frames still arriving).
    std::string script = "wait 2; stats";
    for (int k = 0; k < Phases; ++k)
        script += "; frame " + std::to_string(k) + "; capture " + (dir / ("phase" + std::to_string(k) + ".png")).string() + " overwrite";
    script += "; stats; quit";
    const std::string command = "LD_PRELOAD=" + test::quoted(PHASECAST_READ_GATE_SHIM) + " PHASECAST_GATE_FILE=" + test::quoted(file.string()) +
                                " PHASECAST_GATE_BYTES=" + std::to_string(firstMember) + " PHASECAST_GATE_OPEN=" + test::quoted(gate.string()) +
                                " " + test::quoted(PHASECAST_BINARY) + " view " + test::quoted(file.string()) + " --size " + Window + " " +
                                extraOptions + " --script " + test::quoted(script) + " 2>&1";
    GatedRun run;
    FILE* viewer = popen(command.c_str(), "r");
    if (!viewer) return run;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), int(buf.size()), viewer)) {
        run.lines.emplace_back(buf.data());
        run.output += run.lines.back();
        // The viewer has told what it drew with frame 0 alone: let the reader go on.
        if (run.lines.back().rfind("stats: ", 0) == 0 && !fs::exists(gate)) std::ofstream(gate) << "open\n";
    }
    run.status = pclose(viewer);
    return run;
}

// Each phase the viewer captured is what `phasecast render` writes of the file (the resident
// load's pictures, byte for byte: ProgressiveLoadTest), and the phases differ.
void expectEveryPhaseAsRendered(const fs::path& dir, const fs::path& file, const std::string& output) {
    const test::CommandResult r = test::runPhasecast("render " + test::quoted(file.string()) + " --out " +
                                                     test::quoted((dir / "render").string()) + " --size " + Window +
                                                     " --phases all --quiet --overwrite");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (int k = 0; k < Phases; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "phase_%03d.png", k);
        const fs::path captured = dir / ("phase" + std::to_string(k) + ".png");
        ASSERT_TRUE(fs::exists(captured)) << output;
        const fusion::RgbaImage a = io::readPng(captured), b = io::readPng(dir / "render" / name);
        const test::ImageDifference d = test::compareImages(a, b);
        EXPECT_LE(d.maxDifference, 1) << "phase " << k << ": " << test::writeFailureImages(dir.filename().string() + "-" + std::to_string(k), a, b);
        EXPECT_LE(d.meanDifference, 0.01) << "phase " << k;
        if (k == Phases / 2) EXPECT_GT(test::compareImages(a, io::readPng(dir / "phase0.png")).maxDifference, 8) << "the phases differ";
    }
}

std::vector<std::map<std::string, std::string>> statsOf(const GatedRun& run) {
    std::vector<std::map<std::string, std::string>> stats;
    for (const auto& l : run.lines)
        if (l.rfind("stats: ", 0) == 0) stats.push_back(statsFields(l));
    return stats;
}

}  // namespace

TEST(ProgressiveViewer, FrameZeroIsShownWhileTheOthersArriveThenEveryPhaseIsTheResidentOne) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
    const fs::path dir = fs::weakly_canonical(test::scratchDir("progressive-viewer"));
    const fs::path file = dir / "beating.nii.gz";
    const GatedRun run = runGated(dir, file, writeBeatingNifti(file, 24), "");
    const std::vector<std::string>& lines = run.lines;
    const std::string& output = run.output;
    ASSERT_TRUE(WIFEXITED(run.status) && WEXITSTATUS(run.status) == 0) << output;

    std::size_t openedAt = lines.size(), allReadAt = lines.size(), firstStatsAt = lines.size();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].rfind("stats: ", 0) == 0 && firstStatsAt == lines.size()) firstStatsAt = i;
        if (lines[i].find("phase 0 shown, reading the other " + std::to_string(Phases - 1) + " frames") != std::string::npos) openedAt = i;
        if (lines[i].find("all " + std::to_string(Phases) + " frames read") != std::string::npos) allReadAt = i;
    }
    const auto stats = statsOf(run);
    ASSERT_EQ(stats.size(), 2u) << output;
    // Before the gate opened: pictures drawn from frame 0, the only frame resident, with the
    // reading progress on screen in each of them.
    const auto& early = stats[0];
    EXPECT_GE(field(early, "frames"), 2) << output;
    EXPECT_EQ(field(early, "resident"), 1) << output;
    EXPECT_EQ(field(early, "of"), Phases) << output;
    EXPECT_EQ(field(early, "reading"), 1) << output;
    EXPECT_EQ(field(early, "shown"), 0) << "every phase is drawn from frame 0 while it is the only one in\n" << output;
    EXPECT_EQ(field(early, "progress_drawn"), field(early, "frames")) << "the progress is shown in every picture drawn while frames arrive";
    EXPECT_LT(openedAt, firstStatsAt) << "the viewer said it shows phase 0 and reads the others\n" << output;
    EXPECT_LT(firstStatsAt, allReadAt) << "and only later that every frame was read\n" << output;
    EXPECT_LT(allReadAt, lines.size()) << output;
    const auto& late = stats[1];
    EXPECT_EQ(field(late, "resident"), Phases);
    EXPECT_EQ(field(late, "reading"), 0);
    EXPECT_EQ(field(late, "uploads"), Phases) << "each frame uploaded once";
    EXPECT_EQ(field(late, "gl_errors"), 0);
    expectEveryPhaseAsRendered(dir, file, output);
}

// Over the GPU budget (two 512 KiB frames of ring in 1 MiB) the sequence streams while it
// arrives: phase 0 drawn from frame 0 at once, and every capture waits for its own frame.
TEST(ProgressiveViewer, ASequenceOverTheGpuBudgetStreamsFromFrameZeroWhileItArrives) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
    const fs::path dir = fs::weakly_canonical(test::scratchDir("progressive-viewer-streamed"));
    const fs::path file = dir / "beating.nii.gz";
    const GatedRun run = runGated(dir, file, writeBeatingNifti(file, 64), "--gpu-budget 1");
    ASSERT_TRUE(WIFEXITED(run.status) && WEXITSTATUS(run.status) == 0) << run.output;
    const auto stats = statsOf(run);
    ASSERT_EQ(stats.size(), 2u) << run.output;
    EXPECT_GE(field(stats[0], "frames"), 2) << run.output;
    EXPECT_EQ(field(stats[0], "reading"), 1) << run.output;
    EXPECT_EQ(field(stats[0], "shown"), 0) << run.output;
    // The ring's two slots (its least) and the small textures, not the six frames resident.
    EXPECT_LE(field(stats[0], "gpu_bytes"), 2 * (512 << 10) + (64 << 10)) << "streamed\n" << run.output;
    EXPECT_EQ(field(stats[1], "reading"), 0);
    EXPECT_EQ(field(stats[1], "gl_errors"), 0);
    expectEveryPhaseAsRendered(dir, file, run.output);
}

// A .nii.gz whose gzip stream ends after 3 of its 6 frames (issue 22): the viewer keeps the
// frames read and never draws a stand-in for the others. A scripted capture of a frame that was
// read is written; one of a frame the file did not give fails with exit 3 and names it, as
// `render` of the same file fails.
TEST(ProgressiveViewer, ACutShortFileKeepsItsFramesAndACaptureOfAMissingOneExitsThree) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
    const fs::path dir = fs::weakly_canonical(test::scratchDir("progressive-viewer-cut"));
    fusion::VolumeGeometry g;
    g.dims = ivec3(16);
    g.spacing = dvec3(2.0);
    const auto seq = test::sampleOnGrid(g, Phases, [](const dvec3& p, double phi) { return 0.2 + 0.6 * phi + 0.01 * p.x; });
    const std::string bytes = test::niftiBytes(*seq);
    const std::size_t threeFrames = 352 + 3 * seq->bytesPerFrame();
    // The header and frames 0-2 whole, then the rest's member cut after 40 bytes of its stream.
    const std::string rest = test::gzipMember(bytes.substr(threeFrames));
    const fs::path file = dir / "cut.nii.gz";
    std::ofstream(file, std::ios::binary) << test::gzipMember(bytes.substr(0, threeFrames)) << rest.substr(0, 40);
    fs::remove(dir / "read.png");
    fs::remove(dir / "missing.png");
    const std::string script = "frame 1; capture " + (dir / "read.png").string() + "; frame 4; capture " + (dir / "missing.png").string() + "; quit";
    const test::CommandResult r =
        test::runPhasecast("view " + test::quoted(file.string()) + " --size 96x96 --script " + test::quoted(script));
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_TRUE(fs::exists(dir / "read.png")) << "frame 1 was read: its capture is written\n" << r.output;
    EXPECT_FALSE(fs::exists(dir / "missing.png")) << "frame 4 is not in the file: no picture of it\n" << r.output;
    EXPECT_NE(r.output.find("frames 4-6 of 6 are missing"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("frame 5 of 6"), std::string::npos) << "the refusal names the frame\n" << r.output;
    EXPECT_NE(r.output.find("cut.nii.gz"), std::string::npos) << r.output;
}
