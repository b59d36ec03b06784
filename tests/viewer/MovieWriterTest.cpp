// io/video/MovieWriter: movies read back with OpenCV have the frames and size written; the PNG
// fallback numbers its frames; existing files are refused; an unfinished movie leaves nothing.
#include "io/InputError.h"
#include "io/video/MovieWriter.h"
#include "io/video/PngWriter.h"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>

using namespace phasecast;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("phasecast-movie-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

fusion::RgbaImage frame(int w, int h, int k) {
    fusion::RgbaImage img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.at(x, y);
            p[0] = std::uint8_t(x * 4 + k * 10), p[1] = std::uint8_t(y * 4), p[2] = std::uint8_t(k * 30), p[3] = 255;
        }
    return img;
}

int countFrames(const fs::path& file, cv::Size& size) {
    cv::VideoCapture cap(file.string());
    if (!cap.isOpened()) return -1;
    int n = 0;
    for (cv::Mat m; cap.read(m); ++n) size = m.size();
    return n;
}
}  // namespace

class MovieWriterFormats : public ::testing::TestWithParam<const char*> {};

TEST_P(MovieWriterFormats, ReadsBackWithTheFrameCountAndSize) {
    const fs::path dir = scratch(std::string("fmt") + (GetParam() + 1));
    const fs::path file = dir / (std::string("m") + GetParam());
    io::MovieOptions o;
    o.fps = 12;
    o.size = {64, 48};
    io::MovieWriter w(file, o);
    for (int k = 0; k < 7; ++k) w.write(frame(64, 48, k));
    EXPECT_FALSE(fs::exists(file)) << "written under a temporary name until finished";
    const fs::path written = w.finish();
    if (w.isPngSequence()) GTEST_SKIP() << "no " << GetParam() << " codec in this OpenCV; wrote PNG frames to " << written;
    EXPECT_EQ(written, file);
    cv::Size size;
    EXPECT_EQ(countFrames(file, size), 7);
    EXPECT_EQ(size, cv::Size(64, 48));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "no temporary left";
    EXPECT_THROW(io::MovieWriter(file, o), io::OutputError) << "an existing movie is not replaced unless asked";
    o.overwrite = io::Overwrite::Yes;
    EXPECT_NO_THROW(io::MovieWriter(file, o));
    fs::remove_all(dir);
}
INSTANTIATE_TEST_SUITE_P(Containers, MovieWriterFormats, ::testing::Values(".avi", ".mp4"));

TEST(MovieWriter, PngSequenceFallbackNumbersFrames) {
    const fs::path dir = scratch("png");
    io::MovieOptions o;
    o.size = {20, 10};
    o.forcePngSequence = true;
    io::MovieWriter w(dir / "beat.mp4", o);
    for (int k = 0; k < 3; ++k) w.write(frame(20, 10, k));
    const fs::path written = w.finish();
    EXPECT_EQ(written, dir / "beat_frames");
    EXPECT_TRUE(fs::exists(written / "frame_00002.png"));
    EXPECT_FALSE(fs::exists(written / "frame_00003.png"));
    EXPECT_EQ(io::readPng(written / "frame_00001.png").pixels, frame(20, 10, 1).pixels);
    fs::remove_all(dir);
}

TEST(MovieWriter, CancelledMovieLeavesNothingAndBadTargetsAreRefused) {
    const fs::path dir = scratch("cancel");
    io::MovieOptions o;
    o.size = {32, 32};
    {
        io::MovieWriter w(dir / "c.avi", o);
        w.write(frame(32, 32, 0));
        EXPECT_THROW(w.write(frame(16, 16, 0)), std::invalid_argument);
    }
    EXPECT_TRUE(fs::is_empty(dir));
    EXPECT_THROW(io::MovieWriter(dir / "c.gif", o), io::InputError);
    EXPECT_THROW(io::MovieWriter(dir / "missing" / "c.avi", o), io::OutputError);
    fs::remove_all(dir);
}

TEST(MovieWriter, FrameScheduleCoversWholeCycles) {
    // 60 bpm, 10 fps: 10 frames a beat, phases 0, 0.1, ... repeating.
    EXPECT_EQ(io::movieFrameCount(2, 10, 60), 20u);
    EXPECT_EQ(io::movieFrameCount(1, 25, 75), 20u);
    EXPECT_NEAR(io::movieFramePhase(3, 10, 60), 0.3, 1e-12);
    EXPECT_NEAR(io::movieFramePhase(13, 10, 60), 0.3, 1e-12);
    EXPECT_EQ(io::movieFrameCount(0.001, 10, 60), 1u);
}
