// The voxels of a NIfTI-1 or NIfTI-2 file, read front to back straight into one buffer per frame
// (the file stores frame after frame), in the order stored (qfac = -1 reverses nothing: the
// reflection is in the geometry): plain files by fread, .nii.gz through GzipStream (ISA-L,
// streaming). Each frame is handed over the moment its bytes are in, so that a caller can upload
// and show phase 0 while the others are still inflating; nothing whole-file is ever held (no
// packed copy, no inflated copy): the frames are all the memory a read takes, plus 1 MiB.
// Byte order and wide types (int32, uint32, int64, uint64, float64 -> float32, as MetaImage's)
// are handled here, one frame at a time.
#pragma once

#include "fusion/Math.h"
#include "fusion/VolumeSequence.h"
#include "io/nifti/NiftiHeaderCheck.h"
#include "io/Progress.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace phasecast::io {

struct NiftiVoxels {
    NiftiHeaderSummary header;
    ivec3 dims;
    int frames = 1;
    int components = 1;  // 3 for RGB24, 4 for RGBA32
};

// Frame `k` complete, on the reading thread, in file order (0, 1, ...).
using NiftiFrameSink = std::function<void(std::size_t k, fusion::FrameData frame)>;

// Throws InputError for a truncated or corrupt data block (possibly after some frames were
// handed over: the caller drops them). Bytes after the data the header needs are not read into
// the image; `notes` (when given) gets a line saying how many there were.
// `buffers` (may be empty) gives each frame's buffer.
void readNiftiFrames(const std::filesystem::path& file, const NiftiVoxels& voxels, const NiftiFrameSink& sink,
                     const Progress& progress = {}, std::vector<std::string>* notes = nullptr,
                     const fusion::FrameBufferSource& buffers = {});
// The same, every frame kept.
std::vector<fusion::FrameData> readNiftiFrames(const std::filesystem::path& file, const NiftiVoxels& voxels,
                                               const Progress& progress = {}, std::vector<std::string>* notes = nullptr);

}  // namespace phasecast::io
