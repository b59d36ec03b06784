// VTK XML image data (.vti) through vtkXMLImageDataReader: one frame, its point scalars,
// origin, spacing and the direction matrix VTK 9.1 stores (taken as LPS, the world of this
// tool). The header's extent is checked against the file size before VTK allocates.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <filesystem>

namespace phasecast::io {

fusion::VolumeSequence readVti(const std::filesystem::path& file, const Progress& progress = {});

}  // namespace phasecast::io
