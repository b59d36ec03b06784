#include "io/video/PngWriter.h"

#include "io/InputError.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>
#include <string>
#include <vector>

namespace phasecast::io {

void writePng(const fusion::RgbaImage& image, const std::filesystem::path& file, Overwrite overwrite) {
    if (image.width <= 0 || image.height <= 0) throw OutputError(file, "empty image");
    cv::Mat rgba(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.pixels.data()));
    cv::Mat bgra;
    cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
    writeOutputFile(file, overwrite, encodePng(bgra, file));
}

std::string encodePng(const cv::Mat& bgra, const std::filesystem::path& file) {
    // Encoded in memory, so that every byte reaches the disk through the output module's checked
    // writes (libpng's own stdio writes report nothing of a full disk).
    std::vector<unsigned char> bytes;
    bool encoded = false;
    try {
        encoded = cv::imencode(".png", bgra, bytes);
    } catch (const cv::Exception& e) {
        throw OutputError(file, std::string("OpenCV could not encode the PNG: ") + e.what());
    }
    if (!encoded || bytes.empty()) throw OutputError(file, "OpenCV could not encode the PNG");
    return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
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
