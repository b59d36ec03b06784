#include "io/video/VideoReader.h"

#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/video/PlanarCineBuilder.h"

#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>

namespace phasecast::io {

namespace {
// Video codecs round chroma: a gray picture decodes with R, G, B a few levels apart.
constexpr int kVideoGrayTolerance = 6;

std::string lowerExtension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}
}  // namespace

bool isVideoFile(const std::filesystem::path& file) {
    const std::string ext = lowerExtension(file);
    return ext == ".avi" || ext == ".mp4" || ext == ".mov" || ext == ".mkv";
}

fusion::VolumeSequence readVideo(const std::filesystem::path& file, const Progress& progress) {
    std::error_code ec;
    requireRegularFile(file);
    if (progress) progress(0.0, "decoding video");

    // Only file backends: GStreamer would also take URLs and pipelines, OpenCV's image-sequence
    // backend would read "%d" in a name as a pattern.
    cv::VideoCapture capture;
    bool opened = false;
    for (int api : {int(cv::CAP_FFMPEG), int(cv::CAP_OPENCV_MJPEG)}) {
        try {
            opened = capture.open(file.string(), api) && capture.isOpened();
        } catch (const cv::Exception&) {
            opened = false;
        }
        if (opened) break;
    }
    if (!opened) throw InputError(file, "stream", "could not be opened as a video (not a video file, or no decoder for its codec)");

    const double width = capture.get(cv::CAP_PROP_FRAME_WIDTH), height = capture.get(cv::CAP_PROP_FRAME_HEIGHT);
    if (!(width >= 1.0 && height >= 1.0 && width * height * 3.0 <= double(MaxImageBytes)))
        throw InputError(file, "frame size", "the video reports an impossible frame size (" + std::to_string(width) + " x " +
                                                 std::to_string(height) + ")");
    const double reportedFrames = capture.get(cv::CAP_PROP_FRAME_COUNT);
    const double fps = capture.get(cv::CAP_PROP_FPS);

    PlanarCineBuilder builder(file, kVideoGrayTolerance);
    cv::Mat frame;
    // read() returns false at the end of the stream and on a frame it cannot decode; either ends
    // the cine. The builder bounds the count, so a stream that never ends cannot loop forever.
    while (true) {
        bool got = false;
        try {
            got = capture.read(frame);
        } catch (const cv::Exception& e) {
            throw InputError(file, "frame " + std::to_string(builder.frameCount()), std::string("decoder failed: ") + e.what());
        }
        if (!got || frame.empty()) break;
        builder.add(frame, file, "frame " + std::to_string(builder.frameCount()));
        if (progress && reportedFrames > 0.0)
            progress(std::min(1.0, double(builder.frameCount()) / reportedFrames), "decoding video");
    }
    if (builder.frameCount() == 0) throw InputError(file, "frames", "the video opened but no frame could be decoded");
    const double frameTimeMs = (fps > 0.0 && fps <= 1000.0 && std::isfinite(fps)) ? 1000.0 / fps : 0.0;
    return builder.finish(frameTimeMs);
}

}  // namespace phasecast::io
