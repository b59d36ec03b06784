// NIfTI-1 and NIfTI-2 volumes and sequences (.nii, .nii.gz), 3D or 4D: scl_slope / scl_inter
// kept as rescale, the sform (else the qform) placing the grid in the LPS world with the voxels
// as stored (qfac = -1 is a reflection in the direction matrix, as in nibabel and ITK).
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>

namespace phasecast::io {

fusion::VolumeSequence readNifti(const std::filesystem::path& file, const Progress& progress = {});

}  // namespace phasecast::io
