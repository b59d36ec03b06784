// The volume files phasecast reads without VTK, OpenCV or GDCM, and their dispatch: NIfTI (.nii,
// .nii.gz), MetaImage (.mha, .mhd), NRRD (.nrrd, .nhdr; Slicer's .seq.nrrd too) and PLUS
// sequences (.igs.mha, .igs.nrrd) read as volumes. Part of phasecast_io_volumes, which the lean
// GPU binary phasecast-gpu links; io/VolumeReader.h (phasecast_io) adds VTK images, DICOM,
// videos and picture folders over it.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>
#include <string>

namespace phasecast::io {

// The lean format a file's name says ("NIfTI", "MetaImage", "NRRD", "PLUS sequence (MetaImage)",
// "PLUS sequence (NRRD)"), or "" when none. Nothing is opened.
std::string volumeFileFormatOf(const std::filesystem::path& file);

// True for names PLUS gives its sequence files (.igs.mha, .seq.mha, .igs.mhd, .igs.nrrd,
// .igs.nhdr); io/tracked reads them as tracked sequences, readVolumeFile as volumes.
bool isTrackedSequenceName(const std::filesystem::path& file);

// Throws InputError unless `file` exists (or can be reached at all).
void requireExistingInput(const std::filesystem::path& file);

// What every volume reader checks before it opens `file`: it is a regular file, never a FIFO or a
// device (reading one would wait or never end), unless `folderFormat` (a format that is a folder);
// it becomes an input that no output of this command may replace; what its header says it
// decodes to fits the host memory budget (io/SourceSize.h). Throws InputError.
void admitVolumeInput(const std::filesystem::path& file, bool folderFormat);

// Reads a file of a format volumeFileFormatOf names (NIfTI with the ACDC Info.cfg beside it
// applied, io/AcdcInfo.h). Throws InputError for a bad file or any other format.
fusion::VolumeSequence readVolumeFile(const std::filesystem::path& file, const Progress& progress = {});

}  // namespace phasecast::io
