#include "io/PngWriter.h"

#include "io/InputError.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>

namespace phasecast::io {

void writePng(const fusion::RgbaImage& image, const std::filesystem::path& file, Overwrite overwrite) {
    if (image.width <= 0 || image.height <= 0) throw InputError(file, "", "empty image");
    cv::Mat rgba(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.pixels.data()));
    cv::Mat bgra;
    cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
    writeAtomically(file, overwrite, [&](const std::filesystem::path& tmp) {
        if (!cv::imwrite(tmp.string(), bgra)) throw InputError(file, "", "OpenCV could not write the PNG");
    });
}

fusion::RgbaImage readPng(const std::filesystem::path& file) {
    const cv::Mat m = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    if (m.empty()) throw InputError(file, "", "not a readable image");
    cv::Mat rgba;
    if (m.channels() == 4) cv::cvtColor(m, rgba, cv::COLOR_BGRA2RGBA);
    else if (m.channels() == 3) cv::cvtColor(m, rgba, cv::COLOR_BGR2RGBA);
    else cv::cvtColor(m, rgba, cv::COLOR_GRAY2RGBA);
    if (rgba.depth() != CV_8U) throw InputError(file, "", "expected an 8-bit image");
    fusion::RgbaImage out(rgba.cols, rgba.rows);
    for (int y = 0; y < rgba.rows; ++y) std::memcpy(out.at(0, y), rgba.ptr(y), std::size_t(rgba.cols) * 4);
    return out;
}

}  // namespace phasecast::io
