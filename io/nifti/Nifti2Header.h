// The 540-byte NIfTI-2 header (nifti2.h) of a VolumeSequence, as the NIfTI writer stores it:
// its own serialisation because VTK 9.1's vtkNIFTIImageWriter casts dims to short even for
// NIfTI-2 (a 40000-voxel axis comes out as -25536), which is the one case NIfTI-2 is needed for.
// The fields are those VTK writes for NIfTI-1, so both versions read back alike: sform (code 2,
// aligned) and qform (code 1, scanner; qfac -1 for a left-handed grid) from the LPS geometry
// converted to RAS, dim[0] 4 with the frames in dim[4] and pixdim[4] the frame time in seconds
// (1 when unknown), scl_slope/scl_inter the rescale, units not set. Little-endian (the host's).
#pragma once

#include "fusion/VolumeSequence.h"

#include <string>

namespace phasecast::io {

constexpr std::size_t Nifti2HeaderBytes = 540;
constexpr std::size_t Nifti2VoxOffset = 544;  // the header and an empty extension flag

// The header and the 4-byte extension flag (no extensions): Nifti2VoxOffset bytes, after which
// the frames follow one after another. Throws std::invalid_argument for a sample layout NIfTI
// has no datatype for here (more than one component unless 8-bit RGB or RGBA).
std::string nifti2Header(const fusion::VolumeSequence& sequence);

}  // namespace phasecast::io
