// DICOM through GDCM: a single file (one image, a multi-frame cine of one plane such as an echo
// or an MR cine, or a multi-frame stack: enhanced MR/CT/US, grid frame offsets), a folder holding
// one series (single-frame images grouped into one volume per phase by Trigger Time, or
// multi-frame stacks), or a DICOMDIR. Conventions are
// in docs/FILE_FORMATS.md, "DICOM, video and image folders".
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>
#include <vector>

namespace phasecast::io {

// A file named *.dcm, or one with the "DICM" marker after the 128-byte preamble.
bool isDicomFile(const std::filesystem::path& file);
// A folder with at least one DICOM file directly inside it.
bool isDicomFolder(const std::filesystem::path& dir);

// Reads a DICOM file or a folder of one DICOM series. Throws InputError naming the file and tag.
fusion::VolumeSequence readDicom(const std::filesystem::path& fileOrFolder, const Progress& progress = {});

// One DICOM file: dims.z == 1, one frame per DICOM frame, phases from Frame Time (Vector).
fusion::VolumeSequence readDicomFile(const std::filesystem::path& file, const Progress& progress = {});

// A folder of files of one series: single-frame files (one volume per cardiac phase), or
// multi-frame objects whose frames are placed (enhanced files per slice or per phase). A folder
// without DICOM files but with a DICOMDIR reads the DICOMDIR.
fusion::VolumeSequence readDicomSeries(const std::filesystem::path& dir, const Progress& progress = {});

// The same for a list of files of one series; `where` names the series in messages.
fusion::VolumeSequence readDicomSeriesFiles(const std::vector<std::filesystem::path>& files, const std::filesystem::path& where,
                                            const Progress& progress = {});

// A file named DICOMDIR (case-insensitively).
bool isDicomDirName(const std::filesystem::path& file);

// A DICOMDIR: the image files its records reference, read as one series (several series are
// refused, naming them). Referenced File IDs must stay inside the DICOMDIR's folder.
fusion::VolumeSequence readDicomDir(const std::filesystem::path& dicomdir, const Progress& progress = {});

}  // namespace phasecast::io
