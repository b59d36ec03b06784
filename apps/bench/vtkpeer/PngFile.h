// Writes an RgbaImage as PNG (stb_image_write, header-only: the peer binary gains no library).
#pragma once

#include "fusion/Image.h"

#include <string>

namespace phasecast::bench {

// False when the file could not be written.
bool writePng(const fusion::RgbaImage& image, const std::string& path);

}  // namespace phasecast::bench
