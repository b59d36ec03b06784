// The voxels of a NIfTI-1 or NIfTI-2 file, read in one pass into one buffer per frame (the file
// stores frame after frame), in the order stored (qfac = -1 reverses nothing: the reflection is
// in the geometry): plain files straight from disk, .nii.gz through libdeflate (whole-buffer,
// several times faster than streaming zlib) when the gzip trailer vouches for the size, else
// streaming zlib (files of several gzip members). Byte order and wide types (int32, uint32,
// int64, uint64, float64 -> float32, as MetaImage's) are handled here.
#pragma once

#include "fusion/Math.h"
#include "fusion/VolumeSequence.h"
#include "io/nifti/NiftiHeaderCheck.h"
#include "io/Progress.h"

#include <filesystem>
#include <string>
#include <vector>

namespace phasecast::io {

struct NiftiVoxels {
    NiftiHeaderSummary header;
    ivec3 dims;
    int frames = 1;
    int components = 1;  // 3 for RGB24, 4 for RGBA32
};

// Throws InputError for a truncated or corrupt data block. Bytes after the data the header
// needs are not read into the image; `notes` (when given) gets a line saying how many there were.
std::vector<fusion::FrameData> readNiftiFrames(const std::filesystem::path& file, const NiftiVoxels& voxels,
                                               const Progress& progress = {}, std::vector<std::string>* notes = nullptr);

}  // namespace phasecast::io
