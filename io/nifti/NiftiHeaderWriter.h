// The NIfTI-1 (348-byte, nifti1.h) and NIfTI-2 (540-byte, nifti2.h) header of a VolumeSequence,
// as the NIfTI writer stores it: one serialisation for both versions, so that they hold the same
// fields and read back alike. Not VTK's vtkNIFTIImageWriter: VTK 9.1 casts dims to short even for
// NIfTI-2 (a 40000-voxel axis comes out as -25536), writes xyzt_units 0 (so no reader takes
// pixdim[4] as the frame time) and takes no left-handed qform.
// Fields: sform (code 2, aligned) and qform (code 1, scanner; qfac -1 for a left-handed grid)
// from the LPS geometry converted to RAS; dim[0] 4 with the frames in dim[4]; pixdim[4] the frame
// time in seconds with xyzt_units NIFTI_UNITS_MM | NIFTI_UNITS_SEC (10), as ITK, 3D Slicer,
// dcm2niix and FSL write it; with no frame time, pixdim[4] 1 and the time unit left unknown
// (xyzt_units NIFTI_UNITS_MM), so that no reader invents one; scl_slope/scl_inter the rescale.
// Little-endian (the host's).
#pragma once

#include "fusion/VolumeSequence.h"

#include <cstddef>
#include <string>

namespace phasecast::io {

// nifti1.h's xyzt_units codes phasecast writes.
constexpr int NiftiUnitsMm = 2;
constexpr int NiftiUnitsSec = 8;

// sizeof_hdr of NIfTI-`version` (1 or 2): 348 or 540.
constexpr std::size_t niftiHeaderBytes(int version) { return version == 2 ? 540 : 348; }
// vox_offset: the header and an empty 4-byte extension flag, 352 or 544.
constexpr std::size_t niftiVoxOffset(int version) { return niftiHeaderBytes(version) + 4; }

// The header and the extension flag (no extensions) of NIfTI-`version` (1 or 2): niftiVoxOffset
// bytes, after which the frames follow one after another. Throws std::invalid_argument for a
// sample layout NIfTI has no datatype for here (more than one component unless 8-bit RGB or RGBA).
std::string niftiHeader(const fusion::VolumeSequence& sequence, int version);

}  // namespace phasecast::io
