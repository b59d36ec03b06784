// Stored end-to-end baselines: whole pictures from the command (tests/baselines/baselines.txt:
// the demo's 3D view, the demo's fused ultrasound plane view, an ACDC 2x2 layout), compared
// with the stored PNGs per pixel against a largest and a mean difference, as Magnum's
// CompareImageToFile and VTK's regression baselines do. They catch what no unit test names: a
// changed default, a colour map, an annotation, a camera fit. A picture changed on purpose is
// stored again with scripts/refresh-baselines.sh (and looked at).
#include "support/ImageCompare.h"
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "io/video/PngWriter.h"

#include <fstream>
#include <optional>
#include <sstream>

using namespace phasecast;
using test::quoted;

namespace {

// The largest difference of one channel of one pixel, and the mean over every channel of every
// pixel, in grey levels. On llvmpipe (CI) the pictures are the stored bytes; a GPU's float
// rounding moves edges by a few levels (test::MaxReferenceDifference).
constexpr int MaxDifference = test::MaxReferenceDifference;
constexpr double MaxMeanDifference = 0.5;

const std::filesystem::path BaselineDir = PHASECAST_BASELINE_DIR;

struct Baseline {
    std::string name, needs, arguments;
};

std::string trimmed(const std::string& s) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The table's row of this name (the same table the refresh script reads).
std::optional<Baseline> baseline(const std::string& name) {
    std::ifstream in(BaselineDir / "baselines.txt");
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream row(line);
        Baseline b;
        std::getline(row, b.name, '|'), std::getline(row, b.needs, '|'), std::getline(row, b.arguments);
        if (trimmed(b.name) == name) return Baseline{trimmed(b.name), trimmed(b.needs), trimmed(b.arguments)};
    }
    return std::nullopt;
}

std::string substituted(std::string text, const std::string& key, const std::string& value) {
    for (std::size_t at; (at = text.find(key)) != std::string::npos;) text.replace(at, key.size(), value);
    return text;
}

void checkBaseline(const std::string& name) {
    const std::optional<Baseline> b = baseline(name);
    ASSERT_TRUE(b) << "no row '" << name << "' in " << BaselineDir / "baselines.txt";
    if (b->needs != "-") PHASECAST_REQUIRE_DATA(b->needs);
    const auto out = test::scratchDir("baseline-" + name);
    std::string args = substituted(b->arguments, "{data}", quoted(test::dataDir().string()));
    args = substituted(args, "{out}", quoted(out.string()));
    const auto r = test::runCommand(std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + PHASECAST_BINARY, "--quiet " + args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::vector<std::filesystem::path> pictures;
    for (const auto& f : std::filesystem::recursive_directory_iterator(out))
        if (f.path().extension() == ".png") pictures.push_back(f.path());
    ASSERT_EQ(pictures.size(), 1u) << "the command of '" << name << "' writes one picture";

    const fusion::RgbaImage actual = io::readPng(pictures[0]);
    const fusion::RgbaImage expected = io::readPng(BaselineDir / (name + ".png"));
    const test::ImageDifference d = test::compareImages(actual, expected);
    const bool same = d.maxDifference <= MaxDifference && d.meanDifference <= MaxMeanDifference;
    EXPECT_TRUE(same) << name << ": max difference " << d.maxDifference << " (at most " << MaxDifference << "), mean "
                      << d.meanDifference << " (at most " << MaxMeanDifference << "); pictures in "
                      << test::writeFailureImages("baseline-" + name, actual, expected)
                      << " (a change on purpose: scripts/refresh-baselines.sh)";
}

}  // namespace

TEST(Baseline, DemoThreeDimensionalView) { checkBaseline("demo-3d"); }
TEST(Baseline, DemoFusedUltrasoundPlaneView) { checkBaseline("demo-plane"); }
TEST(Baseline, AcdcTwoByTwoLayout) { checkBaseline("acdc-2x2"); }
