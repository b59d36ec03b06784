// A soak of the viewer under Xvfb (issue 10): about 2,000 drawn frames of play, pause, step and
// layout switches (1, 1x2, 2x2, 1+3, plane) at 160x120, driven by a script whose `stats`
// command prints the viewer's own counters. After a warm-up cycle through every layout there
// must be no GL error, no upload, flat GPU memory accounting and at most 5 MB of host memory
// growth; at every `stats` the frame shown is the one nearest the clock's phase, a pause holds
// the phase, a step moves exactly one frame and playback advances the heart time no faster than
// the wall clock. Two paused captures equal `phasecast render` of the same layout and frame.
#include "support/HostMemory.h"
#include "support/ImageCompare.h"
#include "support/RunCommand.h"

#include "io/video/PngWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

using namespace phasecast;
using namespace phasecast::test;
namespace fs = std::filesystem;

namespace {

constexpr const char* Window = "160x120";
constexpr int Phases = 8;      // the phantom's frames sit at phases k/8
constexpr double Bpm = 75.0;   // set by the script: a beat of 0.8 s
constexpr int Cycles = 5;      // the first is the warm-up
const char* const Layouts[] = {"1", "1x2", "2x2", "1+3", "plane"};

// What the script did between the previous `stats` and this one.
enum class Since { Start, Played, Paused, Held, StepForward, StepBack, Layout };

struct Stats {
    std::map<std::string, std::string> fields;
    double number(const std::string& key) const {
        const auto it = fields.find(key);
        return it == fields.end() ? std::nan("") : std::stod(it->second);
    }
    long integer(const std::string& key) const { return std::lround(number(key)); }
};

std::vector<Stats> parseStats(const std::string& output) {
    std::vector<Stats> out;
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("stats: ", 0) != 0) continue;
        Stats s;
        std::istringstream words(line.substr(7));
        for (std::string w; words >> w;)
            if (const auto eq = w.find('='); eq != std::string::npos) s.fields[w.substr(0, eq)] = w.substr(eq + 1);
        out.push_back(std::move(s));
    }
    return out;
}

// The frame nearest phase phi among k/8 (cyclic; ties to the earlier), computed here on its own.
long nearestOfEight(double phi) {
    long k = long(std::floor(phi * Phases));
    const double below = phi * Phases - double(k);
    if (below > 0.5) ++k;
    return k % Phases;
}

// The script and, per `stats`, what came before it.
struct SoakScript {
    std::string text;
    std::vector<Since> events;
    std::size_t warmUpStats = 0;  // index of the stats that ends the warm-up

    void add(const std::string& commands) { text += commands + "; "; }
    void stats(Since since) {
        add("stats");
        events.push_back(since);
    }
};

SoakScript soakScript(const fs::path& dir) {
    SoakScript s;
    s.add("pause; bpm " + std::to_string(int(Bpm)));
    s.stats(Since::Start);
    for (int cycle = 0; cycle < Cycles; ++cycle) {
        for (const char* layout : Layouts) {
            s.add(std::string("layout ") + layout + "; wait 1");
            s.stats(Since::Layout);
            s.add("play; wait 42");
            s.stats(Since::Played);
            s.add("pause");
            s.stats(Since::Paused);
            s.add("wait 5");
            s.stats(Since::Held);
            s.add("step +1");
            s.stats(Since::StepForward);
            s.add("step +1");
            s.stats(Since::StepForward);
            s.add("step -1");
            s.stats(Since::StepBack);
            s.add("toggle; wait 12");
            s.stats(Since::Played);
            s.add("toggle");
            s.stats(Since::Paused);
        }
        // A capture in the warm-up too: its offscreen target and read-back stay for the next.
        if (cycle == 0 || cycle == Cycles / 2) {
            s.add("layout 1+3; frame 5; wait 2; capture " + (dir / (cycle == 0 ? "warm-up.png" : "mid-1+3-frame5.png")).string());
            s.stats(Since::Layout);
        }
        if (cycle == 0) s.warmUpStats = s.events.size() - 1;
    }
    s.add("layout plane; frame 2; wait 2; capture " + (dir / "end-plane-frame2.png").string());
    s.stats(Since::Layout);
    s.add("quit");
    return s;
}

class ViewerSoak : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
        dir = fs::temp_directory_path() / ("phasecast-viewer-soak-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
        const CommandResult r = runPhasecast("phantom --out " + quoted((dir / "phantom").string()) + " --size 32 --phases 8");
        ASSERT_EQ(r.exitCode, 0) << r.output;
    }
    void TearDown() override {
        if (!dir.empty()) fs::remove_all(dir);
    }
    fs::path render(const std::string& layout, int frame) {
        const fs::path out = dir / ("render-" + std::to_string(frame));
        const CommandResult r = runPhasecast("render " + quoted((dir / "phantom" / "scene.json").string()) + " --out " +
                                             quoted(out.string()) + " --layout " + layout + " --size " + Window +
                                             " --phases " + std::to_string(frame) + " --quiet --overwrite");
        EXPECT_EQ(r.exitCode, 0) << r.output;
        char name[32];
        std::snprintf(name, sizeof name, "phase_%03d.png", frame);
        return out / name;
    }
    void expectSamePicture(const fs::path& capture, const fs::path& rendered, const std::string& name) {
        ASSERT_TRUE(fs::exists(capture)) << capture;
        const fusion::RgbaImage a = io::readPng(capture), b = io::readPng(rendered);
        const ImageDifference d = compareImages(a, b);
        EXPECT_LE(d.maxDifference, 1) << name << ": " << writeFailureImages(name, a, b);
        EXPECT_LE(d.meanDifference, 0.01) << name;
    }
    fs::path dir;
};

}  // namespace

TEST_F(ViewerSoak, TwoThousandFramesOfPlayPauseStepAndLayoutsLeakNothing) {
    const SoakScript script = soakScript(dir);
    const CommandResult r = runPhasecast("view " + quoted((dir / "phantom" / "scene.json").string()) + " --size " + Window +
                                         " --script " + quoted(script.text));
    ASSERT_EQ(r.exitCode, 0) << r.output.substr(0, 4000);
    const std::vector<Stats> stats = parseStats(r.output);
    ASSERT_EQ(stats.size(), script.events.size()) << r.output.substr(0, 4000);
    ASSERT_GE(stats.back().integer("frames"), 2000) << "the soak draws at least 2,000 frames";

    const Stats& warm = stats[script.warmUpStats];
    std::printf("viewer soak: %ld frames in %.1f s; after the warm-up (frame %ld) resident %+.2f MB, live heap %+.2f MB\n",
                stats.back().integer("frames"), stats.back().number("wall_s") - stats.front().number("wall_s"),
                warm.integer("frames"), (stats.back().number("rss_kb") - warm.number("rss_kb")) / 1024.0,
                (stats.back().number("heap_kb") - warm.number("heap_kb")) / 1024.0);
    double heartPlayed = 0, wallPlayed = 0;
    for (std::size_t i = 1; i < stats.size(); ++i) {
        const Stats &a = stats[i - 1], &b = stats[i];
        const std::string at = "stats " + std::to_string(i) + " (frame " + std::to_string(b.integer("frames")) + ")";
        const double phase = b.number("phase");
        EXPECT_EQ(b.integer("shown"), nearestOfEight(phase)) << at << ": the frame shown is the one nearest the clock's phase " << phase;
        const double beats = b.number("heart_s") * Bpm / 60.0;
        const double offset = std::abs(beats - std::floor(beats) - phase);
        EXPECT_LT(std::min(offset, 1.0 - offset), 1e-4) << at << ": the phase is the heart time's place in its beat";
        switch (script.events[i]) {
        case Since::Played: {
            EXPECT_EQ(b.integer("playing"), 1) << at;
            const double heart = b.number("heart_s") - a.number("heart_s"), wall = b.number("wall_s") - a.number("wall_s");
            EXPECT_GT(heart, 0.0) << at << ": playback advances the clock";
            EXPECT_LE(heart, wall + 0.01) << at << ": the clock runs no faster than the wall clock";
            heartPlayed += heart;
            wallPlayed += wall;
            break;
        }
        case Since::Paused:
        case Since::Held:
            EXPECT_EQ(b.integer("playing"), 0) << at;
            if (script.events[i] == Since::Held || script.events[i - 1] == Since::Paused ||
                script.events[i - 1] == Since::Held) {
                EXPECT_EQ(b.fields.at("heart_s"), a.fields.at("heart_s")) << at << ": a pause holds the clock";
                EXPECT_EQ(b.integer("shown"), a.integer("shown")) << at;
            }
            break;
        case Since::StepForward:
        case Since::StepBack: {
            const long direction = script.events[i] == Since::StepForward ? 1 : -1;
            EXPECT_EQ(b.integer("playing"), 0) << at;
            EXPECT_EQ(b.integer("shown"), ((a.integer("shown") + direction) % Phases + Phases) % Phases) << at << ": one frame";
            EXPECT_NEAR(phase, double(b.integer("shown")) / Phases, 1e-9) << at << ": a step lands on the frame's phase";
            break;
        }
        case Since::Layout:
        case Since::Start: break;
        }
        if (i <= script.warmUpStats) continue;
        EXPECT_EQ(b.integer("gl_errors"), warm.integer("gl_errors")) << at << ": no GL error after the warm-up";
        EXPECT_EQ(b.fields.at("gpu_bytes"), warm.fields.at("gpu_bytes")) << at << ": GPU memory accounting stays flat";
        EXPECT_EQ(b.integer("uploads"), warm.integer("uploads")) << at << ": playback and layouts upload nothing";
        const double heapGrowthMb = (b.number("heap_kb") - warm.number("heap_kb")) / 1024.0;
        EXPECT_LE(heapGrowthMb, 5.0) << at << ": the live heap grew by " << heapGrowthMb << " MB";
        if (!AddressSanitized) {
            // Under ASan (the viewer is built as this test is) the resident size holds the
            // quarantine of freed blocks, and LSan checks for leaks at exit; the live heap above
            // is what stays flat there.
            const double rssGrowthMb = (b.number("rss_kb") - warm.number("rss_kb")) / 1024.0;
            EXPECT_LE(rssGrowthMb, 5.0) << at << ": resident memory grew by " << rssGrowthMb << " MB";
        }
    }
    EXPECT_EQ(warm.integer("gl_errors"), 0) << "no GL error in the warm-up either";
    EXPECT_GT(heartPlayed, 0.75 * wallPlayed) << "playback follows the wall clock (" << heartPlayed << " s of heart time in "
                                              << wallPlayed << " s)";
    // What the window showed, paused, is what `render` draws for that layout and frame.
    expectSamePicture(dir / "mid-1+3-frame5.png", render("1+3", 5), "soak-mid-1+3");
    expectSamePicture(dir / "end-plane-frame2.png", render("plane", 2), "soak-end-plane");
}
