// Writes a VolumeSequence as NIfTI-1 (.nii or .nii.gz), 4D when it has several frames, with
// sform and qform holding its LPS geometry (converted to NIfTI's RAS). Written to a temporary
// file and renamed, so a failed write leaves nothing half-written.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>

namespace phasecast::io {

void writeNifti(const fusion::VolumeSequence& sequence, const std::filesystem::path& file,
                const Progress& progress = {});

}  // namespace phasecast::io
