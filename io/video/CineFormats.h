// The inputs of the DICOM, video and image-folder readers, for io/VolumeReader's dispatch:
// a DICOM file (.dcm, or the DICM marker), a folder of DICOM files, a video (.avi, .mp4, .mov,
// .mkv) or a folder of pictures.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>
#include <string>

namespace phasecast::io {

// "DICOM", "DICOMDIR", "DICOM series", "video", "image folder", or "" when none of these.
std::string cineFormatOf(const std::filesystem::path& fileOrFolder);

// Reads a file or folder of a format cineFormatOf named.
fusion::VolumeSequence readCineFormat(const std::filesystem::path& fileOrFolder, const std::string& format,
                                      const Progress& progress = {});

}  // namespace phasecast::io
