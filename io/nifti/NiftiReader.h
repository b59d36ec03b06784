// NIfTI-1 and NIfTI-2 volumes and sequences (.nii, .nii.gz), 3D or 4D: scl_slope / scl_inter
// kept as rescale, the sform (else the qform) placing the grid in the LPS world with the voxels
// as stored (qfac = -1 is a reflection in the direction matrix, as in nibabel and ITK).
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <cstddef>
#include <filesystem>
#include <functional>

namespace phasecast::io {

fusion::VolumeSequence readNifti(const std::filesystem::path& file, const Progress& progress = {});

// Frame by frame: the sequence without its voxels (everything from the header; `frames` sized,
// every entry empty), checked, before any voxel is read; then `onFrame(k, data)` on this thread
// as each frame is inflated, in order. `prepare` may adjust the header (phases from a file
// beside it) before it is checked. Keeps no frame itself.
struct NiftiFrameByFrame {
    std::function<void(fusion::VolumeSequence& header)> prepare;
    std::function<void(const fusion::VolumeSequence& header)> onHeader;
    std::function<void(std::size_t k, fusion::FrameData frame)> onFrame;
    fusion::FrameBufferSource buffers;  // may be empty: each frame in a new buffer
};
void readNiftiFrameByFrame(const std::filesystem::path& file, const NiftiFrameByFrame& to, const Progress& progress = {});

}  // namespace phasecast::io
