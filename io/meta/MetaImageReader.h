// MetaImage volumes and sequences (.mha with the data inline, .mhd with a separate raw file,
// zlib-compressed or not): 2D, 3D, 2D+t (NDims 3 with Kinds "domain domain list", as PLUS
// writes its sequence metafiles) and 3D+t (NDims 4). Geometry from ElementSpacing, Offset and
// TransformMatrix, which are LPS already (ITK's convention; AnatomicalOrientation is ignored).
//
// The header is parsed here rather than by vtkMetaImageReader: VTK 9.1's reader leaves
// TransformMatrix out of its output (no direction cosines), reads at most three dimensions
// and trusts DimSize before it allocates. The data is read through zlib with sizes checked.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/meta/MetaHeader.h"
#include "io/Progress.h"

#include <filesystem>

namespace phasecast::io {

// Reads the image; when `header` is given, also returns the header's fields (PLUS per-frame
// transforms, timestamps, statuses).
fusion::VolumeSequence readMetaImage(const std::filesystem::path& file, const Progress& progress = {},
                                     MetaHeader* header = nullptr);

}  // namespace phasecast::io
