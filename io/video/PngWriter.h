// Screenshots: an RgbaImage to PNG, encoded by OpenCV and written by the output module
// (io/output/OutputFile.h: atomic, checked, never replacing an existing file unless asked); and
// PNG back to an RgbaImage (for tests and comparisons).
#pragma once

#include "fusion/Image.h"
#include "io/output/OutputFile.h"

#include <opencv2/core/mat.hpp>

#include <filesystem>
#include <string>

namespace phasecast::io {

void writePng(const fusion::RgbaImage& image, const std::filesystem::path& file, Overwrite overwrite);
// The PNG bytes of a BGRA (or BGR) picture; OutputError naming `file` when encoding fails.
std::string encodePng(const cv::Mat& bgra, const std::filesystem::path& file);
fusion::RgbaImage readPng(const std::filesystem::path& file);

}  // namespace phasecast::io
