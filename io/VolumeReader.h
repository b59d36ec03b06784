// Reads any supported volume or image sequence file into a VolumeSequence, choosing the
// reader by the file's name (.nii, .nii.gz, .mha, .mhd, .nrrd, .nhdr, .vti; PLUS .igs.mha and
// Slicer .seq.nrrd are sequences of those), DICOM files and folders, videos and picture folders.
// Throws InputError for a bad or unknown file. The formats that need no VTK, OpenCV or GDCM go
// through io/VolumeFileReader.h (phasecast_io_volumes), which lean binaries link alone.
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
