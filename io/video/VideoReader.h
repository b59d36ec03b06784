// 2D ultrasound cines stored as video files (.avi, .mp4, .mov, .mkv), decoded through OpenCV's
// FFmpeg backend (else its built-in MJPEG reader): dims.z == 1, UInt8, 1 component when every
// frame is gray, else 3 (RGB). Frame time from the file's frame rate.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>

namespace phasecast::io {

// True for the file names readVideo takes.
bool isVideoFile(const std::filesystem::path& file);

// Throws InputError for a file that does not open or decode as a video, frames that change
// size, or a stream longer than the limits of io/video/PlanarCineBuilder.h.
fusion::VolumeSequence readVideo(const std::filesystem::path& file, const Progress& progress = {});

}  // namespace phasecast::io
