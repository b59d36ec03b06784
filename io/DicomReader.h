// DICOM through GDCM: a single file (one image, or a multi-frame cine of one plane such as an
// echo or an MR cine) or a folder holding one series of single-frame images (one volume, or a
// gated multi-phase series grouped into one volume per phase by Trigger Time). Conventions are
// in docs/FILE_FORMATS.md, "DICOM, video and image folders".
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>

namespace phasecast::io {

// A file named *.dcm, or one with the "DICM" marker after the 128-byte preamble.
bool isDicomFile(const std::filesystem::path& file);
// A folder with at least one DICOM file directly inside it.
bool isDicomFolder(const std::filesystem::path& dir);

// Reads a DICOM file or a folder of one DICOM series. Throws InputError naming the file and tag.
fusion::VolumeSequence readDicom(const std::filesystem::path& fileOrFolder, const Progress& progress = {});

// One DICOM file: dims.z == 1, one frame per DICOM frame, phases from Frame Time (Vector).
fusion::VolumeSequence readDicomFile(const std::filesystem::path& file, const Progress& progress = {});

// A folder of single-frame files of one series: one volume per cardiac phase.
fusion::VolumeSequence readDicomSeries(const std::filesystem::path& dir, const Progress& progress = {});

}  // namespace phasecast::io
