// NRRD volumes and sequences (.nrrd, .nhdr + data file; raw or gzip): 2D, 3D, colour, and a
// list axis of frames as 3D Slicer writes volume sequences (.seq.nrrd) and PLUS writes tracked
// sequences (.igs.nrrd). Space directions and origin place the grid; RAS and LAS spaces are
// converted to LPS.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/meta/NrrdHeader.h"
#include "io/Progress.h"

#include <filesystem>

namespace phasecast::io {

fusion::VolumeSequence readNrrd(const std::filesystem::path& file, const Progress& progress = {},
                                NrrdHeader* header = nullptr);

}  // namespace phasecast::io
