#include "io/video/PlanarCineBuilder.h"

#include "io/CardiacTiming.h"
#include "io/FramePhases.h"
#include "io/InputError.h"

#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <cstring>

namespace phasecast::io {

using namespace fusion;

PlanarCineBuilder::PlanarCineBuilder(std::filesystem::path source, int grayTolerance)
    : source_(std::move(source)), grayTolerance_(grayTolerance) {}

void PlanarCineBuilder::add(const cv::Mat& picture, const std::filesystem::path& where, const std::string& field) {
    if (picture.empty() || picture.dims != 2) throw InputError(where, field, "empty picture");
    const int type = picture.type();
    if (type != CV_8UC1 && type != CV_8UC3 && type != CV_8UC4 && type != CV_16UC1)
        throw InputError(where, field, "unsupported pixel format (expected 8-bit gray or colour, or 16-bit gray)");
    const bool sixteen = type == CV_16UC1;
    if (frames_.empty()) {
        width_ = picture.cols;
        height_ = picture.rows;
        sixteenBit_ = sixteen;
    } else if (picture.cols != width_ || picture.rows != height_) {
        throw InputError(where, field.empty() ? "size" : field,
                         std::to_string(picture.cols) + " x " + std::to_string(picture.rows) + " pixels, but the first frame has " +
                             std::to_string(width_) + " x " + std::to_string(height_));
    } else if (sixteen != sixteenBit_) {
        throw InputError(where, field.empty() ? "bit depth" : field, "bit depth differs from the first frame's");
    }
    const std::size_t frameBytes = std::size_t(width_) * height_ * (sixteenBit_ ? 2 : 3);
    if (frames_.size() + 1 > kMaxCineFrames || std::uint64_t(frameBytes) * (frames_.size() + 1) > MaxImageBytes)
        throw InputError(source_, field.empty() ? "frames" : field,
                         "more than " + std::to_string(std::min<std::uint64_t>(kMaxCineFrames, MaxImageBytes / frameBytes)) +
                             " frames of " + std::to_string(width_) + " x " + std::to_string(height_) + ": beyond the limit");

    auto data = std::make_shared<std::vector<std::byte>>(frameBytes);
    if (sixteenBit_) {
        cv::Mat dst(height_, width_, CV_16UC1, data->data());
        picture.copyTo(dst);
    } else {
        cv::Mat dst(height_, width_, CV_8UC3, data->data());
        if (type == CV_8UC1) cv::cvtColor(picture, dst, cv::COLOR_GRAY2RGB);
        else if (type == CV_8UC3) cv::cvtColor(picture, dst, cv::COLOR_BGR2RGB);
        else cv::cvtColor(picture, dst, cv::COLOR_BGRA2RGB);
        if (allGray_ && type != CV_8UC1) {
            const auto* p = reinterpret_cast<const std::uint8_t*>(data->data());
            for (std::size_t i = 0; i < frameBytes && allGray_; i += 3) {
                const int r = p[i], g = p[i + 1], b = p[i + 2];
                if (std::abs(r - g) > grayTolerance_ || std::abs(g - b) > grayTolerance_ || std::abs(r - b) > grayTolerance_)
                    allGray_ = false;
            }
        }
    }
    frames_.push_back(std::move(data));
}

VolumeSequence PlanarCineBuilder::finish(double frameTimeMs) {
    if (frames_.empty()) throw InputError(source_, "frames", "no frame could be decoded");
    VolumeSequence seq;
    seq.geometry.dims = ivec3(width_, height_, 1);
    seq.spatiallyCalibrated = false;
    if (sixteenBit_) {
        seq.scalarType = ScalarType::UInt16;
        seq.components = 1;
    } else {
        seq.scalarType = ScalarType::UInt8;
        seq.components = allGray_ ? 1 : 3;
    }
    const std::size_t pixels = std::size_t(width_) * height_;
    for (auto& frame : frames_) {
        if (!sixteenBit_ && allGray_) {
            // Gray: one component, the rounded mean that tolerates a codec's chroma noise.
            auto gray = std::make_shared<std::vector<std::byte>>(pixels);
            const auto* p = reinterpret_cast<const std::uint8_t*>(frame->data());
            for (std::size_t i = 0; i < pixels; ++i)
                (*gray)[i] = std::byte((p[3 * i] + 2 * p[3 * i + 1] + p[3 * i + 2] + 2) / 4);
            frame.reset();
            seq.frames.push_back(std::move(gray));
        } else {
            seq.frames.push_back(std::move(frame));
        }
    }
    frames_.clear();
    const int n = int(seq.frames.size());
    if (frameTimeMs > 0.0 && n > 1) {
        seq.frameTimeMs = frameTimeMs;
        assignCinePhases(seq, evenFrameStarts(n, frameTimeMs), 0.0);  // one cycle over the video, assumed
    } else {
        seq.setEvenPhases();
    }
    validateRead(seq, source_, "frames");
    return seq;
}

}  // namespace phasecast::io
