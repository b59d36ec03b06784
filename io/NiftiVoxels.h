// The voxels of a NIfTI-1 file, read in one pass into one buffer per frame (the file stores
// frame after frame): plain files straight from disk, .nii.gz through libdeflate (whole-buffer,
// several times faster than streaming zlib) with a streaming-zlib fallback for multi-member
// files. Byte order, slice order (qfac = -1, as VTK orders slices) and wide types (int32,
// uint32, float64 -> float32) are handled here.
#pragma once

#include "fusion/Math.h"
#include "fusion/VolumeSequence.h"
#include "io/NiftiHeaderCheck.h"
#include "io/Progress.h"

#include <filesystem>
#include <vector>

namespace phasecast::io {

struct NiftiVoxels {
    NiftiHeaderSummary header;
    ivec3 dims;
    int frames = 1;
    int components = 1;          // 3 for RGB24, 4 for RGBA32
    bool reverseSlices = false;  // qfac = -1
};

// Throws InputError for a truncated or corrupt data block.
std::vector<fusion::FrameData> readNiftiFrames(const std::filesystem::path& file, const NiftiVoxels& voxels,
                                               const Progress& progress = {});

}  // namespace phasecast::io
