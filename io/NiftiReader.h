// NIfTI-1 volumes and sequences (.nii, .nii.gz), 3D or 4D, through VTK's reader: scl_slope /
// scl_inter applied as rescale, the sform (else the qform) placing the grid in the LPS world.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>

namespace phasecast::io {

fusion::VolumeSequence readNifti(const std::filesystem::path& file, const Progress& progress = {});

}  // namespace phasecast::io
