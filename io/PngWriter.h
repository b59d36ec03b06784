// Screenshots: an RgbaImage to PNG through OpenCV, written atomically, never replacing an
// existing file unless asked; and PNG back to an RgbaImage (for tests and comparisons).
#pragma once

#include "fusion/Image.h"
#include "io/AtomicFile.h"

#include <filesystem>

namespace phasecast::io {

void writePng(const fusion::RgbaImage& image, const std::filesystem::path& file, Overwrite overwrite);
fusion::RgbaImage readPng(const std::filesystem::path& file);

}  // namespace phasecast::io
