// The viewer in a window (Xvfb in CI, llvmpipe both in the window and headless): its capture
// equals `phasecast render` of the same scene, phase, camera and size; a saved session reopens
// to the same picture; scripted UI actions (play, step, opacity, save, screenshot, movie)
// change what they should; bad input gives exit 3, a bad script exit 2.
#include "support/ImageCompare.h"
#include "support/RunCommand.h"
#include "support/SyntheticVolumes.h"

#include "annotations/AnnotationContent.h"
#include "annotations/AnnotationLayout.h"
#include "fusion/SceneFrame.h"
#include "io/VolumeReader.h"
#include "io/nifti/NiftiWriter.h"
#include "io/video/PngWriter.h"
#include "io/scene/SceneFile.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>

using namespace phasecast;
using namespace phasecast::test;
namespace fs = std::filesystem;

namespace {

// Small on purpose: a 32^3 x 8 phantom with its simulated ultrasound in a 96x72 window keeps
// each viewer run near a second on a 2-core CI machine.
constexpr const char* Window = "96x72";

// Both pictures come from the same ray caster and shaders on the same Mesa llvmpipe, one through
// a GLX window, one through headless EGL; the same program on the same inputs gives the same
// bits, so the tolerance is exact equality up to one level of rounding on a few pixels, should a
// driver path ever differ (max 1, mean below 0.01 levels).
void expectSamePicture(const fs::path& actual, const fs::path& expected, const std::string& name) {
    const fusion::RgbaImage a = io::readPng(actual), b = io::readPng(expected);
    const ImageDifference d = compareImages(a, b);
    EXPECT_LE(d.maxDifference, 1) << name << ": " << writeFailureImages(name, a, b);
    EXPECT_LE(d.meanDifference, 0.01) << name;
}

double meanDifference(const fs::path& a, const fs::path& b) {
    return compareImages(io::readPng(a), io::readPng(b)).meanDifference;
}

nlohmann::json readJson(const fs::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

class ViewerTest : public ::testing::Test {
protected:
    static inline fs::path root;
    static inline fs::path scene;

    static void SetUpTestSuite() {
        root = fs::temp_directory_path() / ("phasecast-viewer-" + std::to_string(::getpid()));
        fs::remove_all(root);
        fs::create_directories(root);
        scene = root / "phantom" / "scene.json";
        const CommandResult r = runPhasecast("phantom --out " + quoted((root / "phantom").string()) + " --size 32 --phases 8");
        ASSERT_EQ(r.exitCode, 0) << r.output;
    }
    static void TearDownTestSuite() { fs::remove_all(root); }

    void SetUp() override {
        if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
        dir = root / ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::create_directories(dir);
    }

    // Without a capture the script must end in `quit` (else the window stays open for a person).
    CommandResult view(const fs::path& sceneFile, const std::string& script, const fs::path& capture) {
        EXPECT_TRUE(!capture.empty() || script.rfind("quit") == script.size() - 4) << "script must end in quit: " << script;
        if (capture.empty() && script.rfind("quit") != script.size() - 4) return {};
        return runPhasecast("view " + quoted(sceneFile.string()) + " --size " + Window + " --script " + quoted(script) +
                            (capture.empty() ? std::string() : " --capture " + quoted(capture.string())));
    }
    // `phasecast render` of frame k (the reference modality's), one PNG.
    fs::path render(const fs::path& sceneFile, int frame, const std::string& size = Window, const std::string& extra = "") {
        const fs::path out = dir / ("render-" + sceneFile.stem().string() + "-" + std::to_string(frame) + "-" + size + extra);
        const CommandResult r = runPhasecast("render " + quoted(sceneFile.string()) + " --out " + quoted(out.string()) +
                                             " --size " + size + " --phases " + std::to_string(frame) + " --quiet --overwrite " + extra);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        char name[32];
        std::snprintf(name, sizeof name, "phase_%03d.png", frame);
        return out / name;
    }
    fs::path dir;
};

}  // namespace

// 8 phases: frame k sits at phase k/8, so "phase 0.25" shows frame 2 of every modality's map.
TEST_F(ViewerTest, CaptureEqualsRenderOfTheSamePhase) {
    const CommandResult r = view(scene, "pause; phase 0.25", dir / "capture.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    expectSamePicture(dir / "capture.png", render(scene, 2), "capture-vs-render");
    EXPECT_GT(coveredFraction(io::readPng(dir / "capture.png")), 0.05) << "the capture shows the heart";
}

TEST_F(ViewerTest, StepMovesOneReferenceFrameEitherWay) {
    ASSERT_EQ(view(scene, "pause; frame 2; step +1", dir / "forward.png").exitCode, 0);
    ASSERT_EQ(view(scene, "pause; frame 2; step -1", dir / "back.png").exitCode, 0);
    expectSamePicture(dir / "forward.png", render(scene, 3), "step-forward");
    expectSamePicture(dir / "back.png", render(scene, 1), "step-back");
    EXPECT_GT(meanDifference(dir / "forward.png", dir / "back.png"), 0.05) << "the heart moved between frames 1 and 3";
}

TEST_F(ViewerTest, OpacityChangeShowsAndSavedSessionReopensToTheSamePicture) {
    const fs::path session = dir / "session.json";
    // Modality 1 is the phantom's 3D ultrasound (volumes first, then planes).
    const CommandResult r = view(scene, "pause; frame 2; opacity 1 0.0; opacity 2 0.2; save " + session.string(), dir / "edited.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json saved = readJson(session);
    EXPECT_EQ(saved["playback"]["playing"], false);
    EXPECT_NEAR(saved["playback"]["phase"].get<double>(), 0.25, 1e-12);
    EXPECT_GT(meanDifference(dir / "edited.png", render(scene, 2)), 0.05) << "the opacity change shows";
    // The session file renders (headless) and reopens (in the window) to the edited picture.
    expectSamePicture(dir / "edited.png", render(session, 2), "session-render");
    ASSERT_EQ(view(session, "wait 1", dir / "reopened.png").exitCode, 0);
    expectSamePicture(dir / "reopened.png", dir / "edited.png", "session-reopened");
}

TEST_F(ViewerTest, PlayAdvancesThePhaseAndSaveRefusesToOverwrite) {
    const fs::path session = dir / "played.json";
    ASSERT_EQ(view(scene, "pause; phase 0.25; bpm 240; play; wait 20; save " + session.string() + "; quit", {}).exitCode, 0);
    const nlohmann::json saved = readJson(session);
    EXPECT_EQ(saved["playback"]["playing"], true);
    EXPECT_EQ(saved["playback"]["bpm"], 240.0);
    EXPECT_NE(saved["playback"]["phase"].get<double>(), 0.25) << "20 frames at 4 beats a second move the phase";
    const auto before = fs::last_write_time(session);
    const CommandResult again = view(scene, "pause; save " + session.string() + "; quit", {});
    EXPECT_EQ(again.exitCode, 5) << again.output;
    EXPECT_NE(again.output.find("not overwriting"), std::string::npos) << again.output;
    EXPECT_EQ(fs::last_write_time(session), before);
    EXPECT_EQ(view(scene, "pause; save " + session.string() + " overwrite; quit", {}).exitCode, 0);
}

TEST_F(ViewerTest, ScreenshotAtAChosenSizeWithASidecarThatReproducesIt) {
    const fs::path shot = dir / "shot.png";
    ASSERT_EQ(view(scene, "pause; frame 5; orbit 30 10; screenshot " + shot.string() + " 120x80; quit", {}).exitCode, 0);
    const fusion::RgbaImage image = io::readPng(shot);
    EXPECT_EQ(image.width, 120);
    EXPECT_EQ(image.height, 80);
    // The sidecar is a scene paused at the shot's phase with its camera: rendering it gives
    // the screenshot back.
    ASSERT_TRUE(fs::exists(dir / "shot.json"));
    EXPECT_NEAR(readJson(dir / "shot.json")["playback"]["phase"].get<double>(), 5.0 / 8.0, 1e-12);
    expectSamePicture(shot, render(dir / "shot.json", 5, "120x80"), "screenshot-sidecar");
    const CommandResult again = view(scene, "pause; screenshot " + shot.string() + "; quit", {});
    EXPECT_EQ(again.exitCode, 5) << "never overwrites without being told: " << again.output;
}

TEST_F(ViewerTest, MovieExportHasTheExpectedFramesAndSize) {
    // 60 bpm (the phantom's), 2 cycles at 8 fps: 16 frames.
    const fs::path movie = dir / "beat.avi";
    const CommandResult r = view(scene, "pause; movie " + movie.string() + " 2 8 64x48; quit", {});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    cv::VideoCapture cap(movie.string());
    ASSERT_TRUE(cap.isOpened()) << r.output;
    int frames = 0;
    cv::Mat m;
    for (; cap.read(m); ++frames) EXPECT_EQ(m.size(), cv::Size(64, 48));
    EXPECT_EQ(frames, 16);
}

TEST_F(ViewerTest, RenderCommandWritesAMovie) {
    const fs::path movie = dir / "cli.mp4";
    const CommandResult r = runPhasecast("render " + quoted(scene.string()) + " --movie " + quoted(movie.string()) +
                                         " --cycles 1.5 --fps 10 --size 48x32 --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    fs::path written = movie;
    if (!fs::exists(movie)) written = dir / "cli_frames";  // no MP4 codec: PNG frames
    ASSERT_TRUE(fs::exists(written)) << r.output;
    if (fs::is_directory(written)) {
        EXPECT_TRUE(fs::exists(written / "frame_00014.png"));
        EXPECT_FALSE(fs::exists(written / "frame_00015.png"));
    } else {
        cv::VideoCapture cap(movie.string());
        int frames = 0;
        for (cv::Mat m; cap.read(m); ++frames) EXPECT_EQ(m.size(), cv::Size(48, 32));
        EXPECT_EQ(frames, 15);
    }
    EXPECT_EQ(runPhasecast("render " + quoted(scene.string()) + " --movie " + quoted(movie.string()) + " --quiet").exitCode, 5)
        << "an existing movie is not replaced without --overwrite";
}

TEST_F(ViewerTest, LandmarkPickingHitsTheHeartAndMissesTheBackground) {
    EXPECT_EQ(view(scene, "pause; pick ref 48 36; quit", {}).exitCode, 0);
    const CommandResult miss = view(scene, "pause; pick ref 0 0; quit", {});
    EXPECT_EQ(miss.exitCode, 2) << miss.output;
    EXPECT_NE(miss.output.find("nothing opaque"), std::string::npos) << miss.output;
}

TEST_F(ViewerTest, BadInputAndBadScripts) {
    const fs::path bad = dir / "bad.json";
    std::ofstream(bad) << "{\"format\": \"phasecast-scene\", \"version\": 1, \"modalities\": 3}";
    const CommandResult r = view(bad, "pause", dir / "never.png");
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("modalities"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "never.png"));
    EXPECT_EQ(view(dir / "missing.json", "pause; quit", {}).exitCode, 3);
    EXPECT_EQ(view(scene, "pause; fly 3; quit", {}).exitCode, 2);
    EXPECT_EQ(view(scene, "pause; opacity 9 0.5; quit", {}).exitCode, 2);
}

namespace {
int differingPixels(const fusion::RgbaImage& a, const fusion::RgbaImage& b, const annotations::Box& box) {
    int n = 0;
    for (int y = box.y; y < box.y + box.h; ++y)
        for (int x = box.x; x < box.x + box.w; ++x) n += std::memcmp(a.at(x, y), b.at(x, y), 3) != 0;
    return n;
}

// The boxes `render` and the viewer use for the 3D view of `sceneFile` at reference frame k.
annotations::AnnotationLayout layoutOf(const fs::path& sceneFile, int k, ivec2 size) {
    const fusion::Scene s = io::readScene(sceneFile);
    const fusion::SceneFrame frame = fusion::frameAt(s, s.referenceSequence()->framePhases[std::size_t(k)]);
    const annotations::AnnotationFonts fonts;
    return annotations::layoutAnnotations(fonts, size, {{0, 0}, size}, annotations::annotations3d(s, frame, s.camera));
}
}  // namespace

TEST_F(ViewerTest, CaptureCarriesTheAnnotationsAndTheKeyTurnsThemOff) {
    ASSERT_EQ(runPhasecast("view " + quoted(scene.string()) + " --size 320x240 --script 'pause; frame 2' --capture " +
                           quoted((dir / "on.png").string())).exitCode, 0);
    ASSERT_EQ(runPhasecast("view " + quoted(scene.string()) + " --size 320x240 --script 'pause; frame 2; annotations off' --capture " +
                           quoted((dir / "off.png").string())).exitCode, 0);
    const fusion::RgbaImage on = io::readPng(dir / "on.png"), off = io::readPng(dir / "off.png");
    expectSamePicture(dir / "on.png", render(scene, 2, "320x240"), "annotated-capture-vs-render");
    expectSamePicture(dir / "off.png", render(scene, 2, "320x240", "--no-annotations"), "plain-capture-vs-render");
    const annotations::AnnotationLayout l = layoutOf(scene, 2, {320, 240});
    EXPECT_GT(differingPixels(on, off, l.timing), 100) << "phase and time in the capture";
    EXPECT_GT(differingPixels(on, off, l.marker), 100) << "orientation marker in the capture";
    EXPECT_GT(differingPixels(on, off, l.legend), 100) << "legend in the capture";
}

TEST_F(ViewerTest, EndDiastoleSetInTheViewerIsTaggedSavedAndRendered) {
    const fs::path session = dir / "marked.json";
    const CommandResult r = view(scene, "pause; frame 3; mark ed; frame 6; mark es; frame 3; save " + session.string(), dir / "ed.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json saved = readJson(session);
    EXPECT_NEAR(saved["playback"]["endDiastolePhase"].get<double>(), 3.0 / 8.0, 1e-12);
    EXPECT_NEAR(saved["playback"]["endSystolePhase"].get<double>(), 6.0 / 8.0, 1e-12);
    // The session renders with the tag on frames 3 and 6 and none on frame 4.
    const ivec2 size{320, 240};
    const annotations::Box tag = layoutOf(session, 3, size).tag;
    const auto tagged = [&](int k) {
        const fusion::RgbaImage with = io::readPng(render(session, k, "320x240"));
        const fusion::RgbaImage without = io::readPng(render(session, k, "320x240", "--no-annotations"));
        return differingPixels(with, without, tag) > tag.w * tag.h / 2;
    };
    EXPECT_TRUE(tagged(3)) << "ED";
    EXPECT_TRUE(tagged(6)) << "ES";
    EXPECT_FALSE(tagged(4));
}

// At the default size the panels dock beside the view: the view in the window is exactly the
// picture `render` makes at the view's size (nothing covers it), and no panel's text is cut off.
TEST_F(ViewerTest, DockedPanelsLeaveTheViewWholeAndNoTextIsCutOff) {
    // The 3D ultrasound hidden (it stays listed in the panels): a llvmpipe frame at this size
    // then takes about a second on the 2-core CI machine.
    nlohmann::json j = readJson(scene);
    j["modalities"][1]["visible"] = false;
    const fs::path cheap = scene.parent_path() / "docked.json";
    std::ofstream(cheap) << j.dump(2);
    const fs::path grab = dir / "window.png";
    const CommandResult r = runPhasecast("view " + quoted(cheap.string()) + " --size 1280x800 --script " +
                                         quoted("pause; frame 2; panel help; wait 1; grab " + grab.string() + "; quit"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("text cut off"), std::string::npos) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("view at (\\d+),(\\d+) size (\\d+)x(\\d+)"))) << r.output;
    const int x0 = std::stoi(m[1]), y0 = std::stoi(m[2]), w = std::stoi(m[3]), h = std::stoi(m[4]);
    EXPECT_GE(x0, 300) << "a side panel on the left";
    EXPECT_GE(w, 700) << "the view keeps most of the window";
    EXPECT_LE(y0 + h, 800 - 20) << "a status bar below";
    const fusion::RgbaImage window = io::readPng(grab);
    fusion::RgbaImage crop(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) std::memcpy(crop.at(x, y), window.at(x0 + x, y0 + y), 4);
    const fusion::RgbaImage expected = io::readPng(render(cheap, 2, std::to_string(w) + "x" + std::to_string(h)));
    const ImageDifference d = compareImages(crop, expected);
    EXPECT_LE(d.maxDifference, 1) << writeFailureImages("docked-view", crop, expected);
}

// The frames of a movie written as MOVIE (MP4/AVI) or, without a codec, as MOVIE_frames/: their
// count and each one's size.
static std::pair<int, std::vector<cv::Size>> movieFrames(const fs::path& movie) {
    std::pair<int, std::vector<cv::Size>> out{0, {}};
    const fs::path frames = movie.parent_path() / (movie.stem().string() + "_frames");
    if (fs::is_directory(frames)) {
        for (const auto& e : fs::directory_iterator(frames)) {
            const fusion::RgbaImage png = io::readPng(e.path());
            out.second.emplace_back(png.width, png.height);
            ++out.first;
        }
        return out;
    }
    cv::VideoCapture cap(movie.string());
    for (cv::Mat m; cap.read(m); ++out.first) out.second.push_back(m.size());
    return out;
}

// A movie of a cine has one frame per acquired phase by default (issue 22): the 8-phase phantom
// at 60 bpm gives 8 frames a cycle at 8 fps, not 25 fps of the clock (25 frames, phases repeated
// or skipped). An explicit --fps keeps the clock's timing.
TEST_F(ViewerTest, RenderMovieOfACineHasOneFramePerAcquiredPhase) {
    const fs::path movie = dir / "phases.avi";
    const CommandResult r = runPhasecast("render " + quoted(scene.string()) + " --movie " + quoted(movie.string()) +
                                         " --cycles 2 --size 48x32 --overwrite");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("wrote 16 frame(s) of 48x32 at 8 fps (one frame per acquired phase)"), std::string::npos) << r.output;
    EXPECT_EQ(movieFrames(movie).first, 16);
    cv::VideoCapture cap(movie.string());
    if (cap.isOpened()) EXPECT_NEAR(cap.get(cv::CAP_PROP_FPS), 8.0, 1e-6);
    const CommandResult clock = runPhasecast("render " + quoted(scene.string()) + " --movie " + quoted(movie.string()) +
                                             " --fps 15 --size 48x32 --overwrite");
    ASSERT_EQ(clock.exitCode, 0) << clock.output;
    EXPECT_EQ(movieFrames(movie).first, 15) << "--fps 15 at 60 bpm: 15 frames a cycle";
}

// Keys run the script commands of the one command table: key 3 is `view left`, key r is
// `reset` (one viewer run, four captures).
TEST_F(ViewerTest, KeysRunTheCommandsOfTheTable) {
    const auto png = [&](const char* name) { return (dir / name).string(); };
    const CommandResult r = view(scene, std::string("pause; frame 2; key 3; capture ") + png("key.png") + "; reset; view left; capture " +
                                            png("command.png") + "; key r; capture " + png("key-reset.png") + "; view left; reset; capture " +
                                            png("home.png") + "; quit",
                                 {});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    expectSamePicture(dir / "key.png", dir / "command.png", "key-3-vs-view-left");
    expectSamePicture(dir / "key-reset.png", dir / "home.png", "key-r-vs-reset");
    EXPECT_GT(meanDifference(dir / "key.png", dir / "home.png"), 0.5) << "key 3 turned the camera";
}

// The movie key (issue 22) writes a new timestamped file each press, never "pass --overwrite",
// at the view's size (the whole window once the panels are hidden), one frame per phase.
TEST_F(ViewerTest, TheMovieKeyWritesANewFileAtTheViewsSizeEachPress) {
    const CommandResult r = runCommand("cd " + quoted(dir.string()) + " && " + quoted(PHASECAST_BINARY),
                                       "view " + quoted(scene.string()) + " --size 200x160 --script " +
                                           quoted("pause; key m; key m; key tab; key m; quit"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("overwrite"), std::string::npos) << r.output;
    std::vector<fs::path> movies;
    const std::regex reported("exporting 8 frames to (phasecast-[0-9-]+\\.mp4) \\(([0-9]+)x([0-9]+) at 8 fps, one frame per acquired phase\\)");
    std::vector<cv::Size> sizes;
    for (std::sregex_iterator m(r.output.begin(), r.output.end(), reported), end; m != end; ++m) {
        movies.push_back(dir / (*m)[1].str());
        sizes.emplace_back(std::stoi((*m)[2].str()), std::stoi((*m)[3].str()));
    }
    ASSERT_EQ(movies.size(), 3u) << r.output;
    EXPECT_NE(movies[0], movies[1]);
    EXPECT_NE(movies[1], movies[2]);
    // The status bar below grows with the first movie's message: the view's height may change.
    EXPECT_EQ(sizes[0].width, sizes[1].width);
    EXPECT_LT(sizes[0].width, 200) << "the docked view, beside the panels";
    EXPECT_EQ(sizes[2], cv::Size(200, 160)) << "the panels hidden: the whole window";
    for (std::size_t i = 0; i < movies.size(); ++i) {
        const auto [count, frameSizes] = movieFrames(movies[i]);
        EXPECT_EQ(count, 8) << movies[i];
        for (const cv::Size& size : frameSizes) EXPECT_EQ(size, sizes[i]) << movies[i];
    }
}

// The Registration panel at 1280x640 (issue 22): its text was cut at the side panel's edge.
TEST_F(ViewerTest, TheRegistrationPanelFitsAt1280x640) {
    nlohmann::json j = readJson(scene);
    j["modalities"][1]["visible"] = false;  // a cheaper frame, as the docked test does
    const fs::path cheap = scene.parent_path() / "registration.json";
    std::ofstream(cheap) << j.dump(2);
    const CommandResult r = runPhasecast("view " + quoted(cheap.string()) + " --size 1280x640 --script " +
                                         quoted("pause; panel registration; wait 1; grab " + (dir / "panel.png").string() + "; quit"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("grab: "), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("text cut off"), std::string::npos) << r.output;
}

// A plane added inside the MR (issue 22) is cut into view: the MR is cut open along it, so that
// the 3D picture shows the plane (the picture with it differs from the one without it where the
// plane is); the session keeps the cut. Before, the MR's opaque tissue hid it.
TEST_F(ViewerTest, APlaneAddedInsideTheMrShowsIn3d) {
    const fs::path mr = scene.parent_path() / "mr.nii.gz";
    const fusion::VolumeSequence heart = io::readVolumeSequence(mr);
    const auto [lo, hi] = heart.geometry.worldBounds();
    const dvec3 centre = 0.5 * (lo + hi);
    fusion::VolumeGeometry g;
    g.dims = {24, 24, 1};
    g.spacing = dvec3(1.5);  // 36 mm square: inside the phantom's heart, which hides it uncut
    // A coronal plane through the centre, face on to the default camera (from the anterior):
    // columns to the patient's left, rows down, its normal posterior; a bright checkerboard.
    g.direction = dmat3(dvec3(1, 0, 0), dvec3(0, 0, -1), dvec3(0, 1, 0));
    g.origin = centre - 11.5 * g.spacing.x * dvec3(1, 0, 0) - 11.5 * g.spacing.y * dvec3(0, 0, -1);
    const double square = 4 * g.spacing.x;
    const auto plane = test::sampleOnGrid(g, 8, [&](const dvec3& p, double) {
        return (int(std::floor((p.x - centre.x) / square + 100)) + int(std::floor((p.z - centre.z) / square + 100))) % 2 ? 1.0 : 0.6;
    });
    io::writeNifti(*plane, dir / "plane.nii.gz");
    const fs::path with = dir / "with.png", without = dir / "without.png", session = dir / "session.json";
    const CommandResult r = runPhasecast("view " + quoted(mr.string()) + " --size 96x96 --script " +
                                         quoted("pause; add " + (dir / "plane.nii.gz").string() + "; capture " + with.string() +
                                                "; visible 1 off; capture " + without.string() + "; save " + session.string() + "; quit"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("cut open along plane"), std::string::npos) << r.output;
    // Measured: 76 pixels of the 96x96 picture differ by more than 30 levels with the cut, 11
    // without it (the MR's tissue in front of the plane).
    const fusion::RgbaImage a = io::readPng(with), b = io::readPng(without);
    int shown = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])) > 30) {
                    ++shown;
                    break;
                }
    EXPECT_GT(shown, 40) << "the plane shows in the picture";
    const nlohmann::json saved = readJson(session);
    EXPECT_FALSE(saved["modalities"][0].value("clipping", nlohmann::json::object()).empty()) << saved["modalities"][0].dump();
}
