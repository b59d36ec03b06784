// Writes a VolumeSequence as NIfTI-1 (348-byte header) or NIfTI-2 (540-byte header), .nii or
// .nii.gz, 4D when it has several frames (pixdim[4] the frame time in seconds, xyzt_units mm and
// s, so that phasecast, nibabel, ITK and Slicer read it back), with sform and qform holding its LPS
// geometry (converted to NIfTI's RAS); both versions through one header (NiftiHeaderWriter.h). NIfTI-1 stores dims as int16, so a
// grid or a frame count beyond 32767 needs NIfTI-2: chosen automatically unless asked for.
// Written through the output module (io/output/OutputFile.h), its length checked before the
// rename, so a failed write leaves nothing half-written and throws OutputError.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"
#include "io/output/OutputFile.h"

#include <filesystem>

namespace phasecast::io {

enum class NiftiVersion {
    Auto,    // NIfTI-1 unless a dimension exceeds 32767, then NIfTI-2
    Nifti1,  // refused (OutputError) when a dimension exceeds 32767
    Nifti2,
};

// The largest dim[] NIfTI-1's int16 fields hold.
constexpr int MaxNifti1Dimension = 32767;

// The command-line number (--nifti-version): 1 or 2; 0 (not given) is Auto.
constexpr NiftiVersion niftiVersionFromNumber(int number) {
    return number == 1 ? NiftiVersion::Nifti1 : number == 2 ? NiftiVersion::Nifti2 : NiftiVersion::Auto;
}

// 1 or 2: the version `requested` gives for this sequence (Auto resolved).
int niftiVersionFor(const fusion::VolumeSequence& sequence, NiftiVersion requested);

void writeNifti(const fusion::VolumeSequence& sequence, const std::filesystem::path& file,
                const Progress& progress = {}, Overwrite overwrite = Overwrite::Yes,
                NiftiVersion version = NiftiVersion::Auto);

}  // namespace phasecast::io
