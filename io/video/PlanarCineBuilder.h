// Collects the decoded pictures of a 2D cine (video frames, the images of a folder) into a
// VolumeSequence with dims.z == 1: 8-bit RGB (RGB order, not OpenCV's BGR), collapsed to one
// gray component when every frame is gray, or 16-bit gray. Refuses a size or depth change
// between frames and more frames than io::MaxImageBytes (or kMaxCineFrames) allow, so a broken
// or endless stream cannot exhaust memory. Internal to io/ (OpenCV types).
#pragma once

#include "fusion/VolumeSequence.h"

#include <opencv2/core/mat.hpp>

#include <filesystem>
#include <vector>

namespace phasecast::io {

// More frames than this in one cine is taken as a broken stream (over an hour at 25 frames/s).
constexpr std::size_t kMaxCineFrames = 100000;

class PlanarCineBuilder {
public:
    // grayTolerance: how far R, G and B may differ for a pixel to count as gray (0 for lossless
    // pictures; a few levels for JPEG and video codecs, whose chroma is rounded).
    PlanarCineBuilder(std::filesystem::path source, int grayTolerance);

    // Adds one picture: CV_8UC1, CV_8UC3 (BGR), CV_8UC4 (BGRA, alpha dropped) or CV_16UC1.
    // `where` names the picture in errors (the image file, or "frame 12").
    void add(const cv::Mat& picture, const std::filesystem::path& where, const std::string& field = "");

    std::size_t frameCount() const { return frames_.size(); }

    // The sequence; phases from frameTimeMs (FileTiming, one cycle over the cine) when it is
    // positive, else evenly spaced. Spacing is 1 mm and spatiallyCalibrated false: pictures
    // carry no pixel size.
    fusion::VolumeSequence finish(double frameTimeMs);

private:
    std::filesystem::path source_;
    int grayTolerance_;
    int width_ = 0, height_ = 0;
    bool sixteenBit_ = false;
    bool allGray_ = true;
    std::vector<std::shared_ptr<std::vector<std::byte>>> frames_;
};

}  // namespace phasecast::io
