// The log channel (apps/Log.h): `phasecast --quiet` silences progress and notes but not errors
// or results, `--verbose` adds debug lines, `--log-file` appends the lines, timed and levelled;
// the default level prints what it always printed.
#include "support/RunCommand.h"
#include "support/TestData.h"

#include <fstream>
#include <iterator>

using namespace phasecast;
using test::quoted;

namespace {

// A 16^3, two-phase phantom MR, made once for the tests of this file.
std::filesystem::path tinyPhantom() {
    static const std::filesystem::path dir = [] {
        const auto d = test::scratchDir("logging-phantom");
        const auto r = test::runPhasecast("phantom --out " + quoted(d.string()) + " --size 16 --phases 2 --overwrite");
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return d;
    }();
    return dir / "mr.nii.gz";
}

std::string renderArgs(const std::string& name) {
    return "render " + quoted(tinyPhantom().string()) + " --out " + quoted(test::scratchDir(name).string()) +
           " --size 32x32 --phases 0 --overwrite";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(Logging, TheDefaultLevelShowsProgressAndNoDebugLines) {
    const auto r = test::runPhasecast(renderArgs("logging-default"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(has(r.output, "rendering phases")) << r.output;
    EXPECT_TRUE(has(r.output, "wrote 1 PNG file(s)")) << r.output;
    EXPECT_FALSE(has(r.output, "render: GL_RENDERER")) << r.output;
}

TEST(Logging, QuietSilencesProgressButNotTheResultOrErrors) {
    const auto r = test::runPhasecast("--quiet " + renderArgs("logging-quiet"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_FALSE(has(r.output, "rendering phases")) << r.output;
    EXPECT_FALSE(has(r.output, "uploading to the GPU")) << r.output;
    EXPECT_TRUE(has(r.output, "wrote 1 PNG file(s)")) << "the result is on stdout, not a diagnostic:\n" << r.output;

    const auto dir = test::scratchDir("logging-quiet-error");
    const auto missing = (dir / "absent.nii.gz").string();
    const auto e = test::runPhasecast("--quiet render " + quoted(missing) + " --out " + quoted((dir / "out").string()));
    EXPECT_EQ(e.exitCode, 3) << e.output;
    EXPECT_TRUE(has(e.output, "phasecast: " + missing)) << e.output;
}

TEST(Logging, VerboseAddsDebugLinesAndALogFileGetsThemTimedAndLevelled) {
    const auto dir = test::scratchDir("logging-verbose");
    const auto logFile = dir / "phasecast.log";
    const auto r = test::runPhasecast("--verbose --log-file " + quoted(logFile.string()) + " " + renderArgs("logging-verbose-out"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(has(r.output, "render: GL_RENDERER ")) << r.output;
    EXPECT_TRUE(has(r.output, "render: 1 phase(s), 1 picture(s) of 32x32 each")) << r.output;
    EXPECT_TRUE(has(r.output, "rendering phases")) << "verbose keeps the progress:\n" << r.output;

    std::ifstream in(logFile);
    const std::string log((std::istreambuf_iterator<char>(in)), {});
    EXPECT_TRUE(has(log, "[debug] render: 1 phase(s), 1 picture(s) of 32x32 each")) << log;
    EXPECT_EQ(log.front(), '[') << "each line starts with its time: " << log;

    EXPECT_EQ(test::runPhasecast("--verbose --quiet " + renderArgs("logging-both")).exitCode, 2) << "--verbose and --quiet exclude each other";
}
