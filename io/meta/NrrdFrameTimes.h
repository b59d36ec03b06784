// Frame times of a NRRD sequence where 3D Slicer writes them (vtkMRMLSequenceStorageNode): the
// key/value pairs "axis N index type:=numeric", "axis N index values:=t0 t1 ...", "axis N
// quantity:=time" and "axis N unit:=s|ms" of the frame axis N. They become cine phases over one
// cycle (io/CardiacTiming.h) with phaseSource FileTiming, and the mean step becomes frameTimeMs.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/meta/NrrdHeader.h"

#include <filesystem>

namespace phasecast::io {

// Leaves the phases as they are when the header has no numeric time index for the frame axis.
// Throws InputError for index values that are not numbers, not one per frame or not ascending.
void applyNrrdFrameTimes(const NrrdHeader& header, const NrrdLayout& layout, fusion::VolumeSequence& sequence,
                         const std::filesystem::path& file);

}  // namespace phasecast::io
