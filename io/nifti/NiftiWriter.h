// Writes a VolumeSequence as NIfTI-1 (.nii or .nii.gz), 4D when it has several frames, with
// sform and qform holding its LPS geometry (converted to NIfTI's RAS). Written through the output
// module (io/output/OutputFile.h), its length checked before the rename, so a failed write
// leaves nothing half-written and throws OutputError.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"
#include "io/output/OutputFile.h"

#include <filesystem>

namespace phasecast::io {

void writeNifti(const fusion::VolumeSequence& sequence, const std::filesystem::path& file,
                const Progress& progress = {}, Overwrite overwrite = Overwrite::Yes);

}  // namespace phasecast::io
