// Reads any supported volume or image sequence file into a VolumeSequence, choosing the
// reader by the file's name (.nii, .nii.gz, .mha, .mhd, .nrrd, .nhdr, .vti; PLUS .igs.mha and
// Slicer .seq.nrrd are sequences of those). Throws InputError for a bad or unknown file.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>
#include <string>

namespace phasecast::io {

fusion::VolumeSequence readVolumeSequence(const std::filesystem::path& file, const Progress& progress = {});

// The format name readVolumeSequence would use ("NIfTI", "MetaImage", "NRRD", "VTK image",
// "PLUS sequence (MetaImage)", "PLUS sequence (NRRD)"), or "" when none.
std::string volumeFormatOf(const std::filesystem::path& file);

}  // namespace phasecast::io
