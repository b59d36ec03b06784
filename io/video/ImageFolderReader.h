// 2D cines stored as a folder of pictures (PNG, JPEG, BMP, TIFF), one frame per file in
// natural name order ("f2.png" before "f10.png"), decoded through OpenCV: dims.z == 1, UInt8
// gray or RGB (16-bit gray PNG/TIFF stays UInt16). No timing: phases evenly spaced.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>
#include <vector>

namespace phasecast::io {

bool isImageFile(const std::filesystem::path& file);
// A folder with at least one picture directly inside it.
bool isImageFolder(const std::filesystem::path& dir);

// The pictures of a folder in frame order (hidden files skipped).
std::vector<std::filesystem::path> imageFilesIn(const std::filesystem::path& dir);

// Throws InputError for an empty folder, a file that does not decode, pictures of mixed
// sizes or depths, or more than io::MaxImageBytes in all (checked from the first picture
// before the rest are read).
fusion::VolumeSequence readImageFolder(const std::filesystem::path& dir, const Progress& progress = {});

}  // namespace phasecast::io
