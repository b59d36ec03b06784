// 2D cines from a video file and from a folder of pictures, written here with OpenCV: frame
// count, size, RGB order (not BGR), gray collapsed to one component, natural file order.
#include "support/TestData.h"

#include "io/video/ImageFolderReader.h"
#include "io/video/VideoReader.h"
#include "io/VolumeReader.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

using namespace phasecast;

namespace {
constexpr int kW = 64, kH = 48;

// Frame k: dark gray background, a pure red (in RGB) square whose x position moves with k.
cv::Mat colourFrame(int k) {
    cv::Mat bgr(kH, kW, CV_8UC3, cv::Scalar(40, 40, 40));
    cv::rectangle(bgr, cv::Rect(4 + 2 * k, 16, 16, 16), cv::Scalar(0, 0, 255), cv::FILLED);  // BGR red
    return bgr;
}

std::array<int, 3> rgbAt(const fusion::VolumeSequence& s, std::size_t frame, int x, int y) {
    const std::size_t i = (std::size_t(y) * s.geometry.dims.x + x) * 3;
    const auto& p = *s.frames[frame];
    return {int(p[i]), int(p[i + 1]), int(p[i + 2])};
}
}  // namespace

TEST(VideoReader, MjpegAviReadsBackAsRgbWithItsFrameRate) {
    const auto dir = test::scratchDir("video-avi");
    const auto file = dir / "cine.avi";
    {
        cv::VideoWriter writer(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, cv::Size(kW, kH), true);
        ASSERT_TRUE(writer.isOpened());
        for (int k = 0; k < 12; ++k) writer.write(colourFrame(k));
    }
    EXPECT_EQ(io::volumeFormatOf(file), "video");
    const fusion::VolumeSequence seq = io::readVolumeSequence(file);
    ASSERT_EQ(seq.frameCount(), 12u);
    EXPECT_EQ(seq.geometry.dims, ivec3(kW, kH, 1));
    ASSERT_EQ(seq.components, 3);
    EXPECT_FALSE(seq.spatiallyCalibrated);
    EXPECT_NEAR(seq.frameTimeMs, 40.0, 1e-6);
    EXPECT_EQ(seq.phaseSource, fusion::PhaseSource::FileTiming);
    EXPECT_NEAR(seq.framePhases[6], 0.5, 1e-9);
    // The square's centre in frame 5 is red in RGB order; the background stays gray.
    const auto red = rgbAt(seq, 5, 4 + 10 + 8, 24);
    EXPECT_GT(red[0], 200);
    EXPECT_LT(red[1], 60);
    EXPECT_LT(red[2], 60);
    const auto bg = rgbAt(seq, 5, 60, 4);
    EXPECT_NEAR(bg[0], 40, 6);
    EXPECT_NEAR(bg[1], 40, 6);
    // In frame 0 the square has not reached x = 22 + 8.
    EXPECT_LT(rgbAt(seq, 0, 30, 24)[0], 80);
}

TEST(VideoReader, GrayVideoHasOneComponent) {
    const auto dir = test::scratchDir("video-gray");
    const auto file = dir / "gray.avi";
    {
        cv::VideoWriter writer(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(kW, kH), true);
        ASSERT_TRUE(writer.isOpened());
        for (int k = 0; k < 5; ++k) {
            cv::Mat g(kH, kW, CV_8UC1);
            for (int y = 0; y < kH; ++y)
                for (int x = 0; x < kW; ++x) g.at<std::uint8_t>(y, x) = std::uint8_t(x * 3 + k * 10);
            cv::Mat bgr;
            cv::cvtColor(g, bgr, cv::COLOR_GRAY2BGR);
            writer.write(bgr);
        }
    }
    const fusion::VolumeSequence seq = io::readVideo(file);
    ASSERT_EQ(seq.frameCount(), 5u);
    EXPECT_EQ(seq.components, 1);
    EXPECT_NEAR(seq.value(4, 20 * kW + 30), 30 * 3 + 40, 6);  // JPEG is lossy
}

TEST(ImageFolderReader, PngFolderInNaturalOrder) {
    const auto dir = test::scratchDir("folder-png");
    // 12 frames named f1..f12: a plain sort would put f10 before f2.
    for (int k = 1; k <= 12; ++k) cv::imwrite((dir / ("f" + std::to_string(k) + ".png")).string(), colourFrame(k));
    std::filesystem::create_directories(dir / ".thumbs");
    EXPECT_EQ(io::volumeFormatOf(dir), "image folder");
    const fusion::VolumeSequence seq = io::readVolumeSequence(dir);
    ASSERT_EQ(seq.frameCount(), 12u);
    EXPECT_EQ(seq.geometry.dims, ivec3(kW, kH, 1));
    ASSERT_EQ(seq.components, 3);
    EXPECT_EQ(seq.phaseSource, fusion::PhaseSource::EvenlySpaced);
    // PNG is lossless: exact red where the square of frame k (file f{k+1}) begins.
    for (int f = 0; f < 12; ++f) {
        const int x0 = 4 + 2 * (f + 1);
        EXPECT_EQ(rgbAt(seq, f, x0, 20), (std::array<int, 3>{255, 0, 0})) << "frame " << f;
        EXPECT_EQ(rgbAt(seq, f, x0 - 1, 20), (std::array<int, 3>{40, 40, 40})) << "frame " << f;
    }
}

TEST(ImageFolderReader, GrayAndSixteenBitPngs) {
    const auto dir = test::scratchDir("folder-png16");
    for (int k = 0; k < 3; ++k) cv::imwrite((dir / ("s" + std::to_string(k) + ".png")).string(),
                                            cv::Mat(10, 12, CV_16UC1, cv::Scalar(1000 * (k + 1))));
    const fusion::VolumeSequence seq = io::readImageFolder(dir);
    ASSERT_EQ(seq.frameCount(), 3u);
    EXPECT_EQ(seq.scalarType, fusion::ScalarType::UInt16);
    EXPECT_DOUBLE_EQ(seq.value(2, 5), 3000.0);
}
