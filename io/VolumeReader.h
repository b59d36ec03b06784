// Reads any supported volume or image sequence file into a VolumeSequence, choosing the
// reader by the file's name (.nii, .nii.gz, .mha, .mhd, .nrrd, .nhdr, .vti; PLUS .igs.mha and
// Slicer .seq.nrrd are sequences of those), DICOM files and folders, videos and picture folders.
// Throws InputError for a bad or unknown file. The formats that need no VTK, OpenCV or GDCM go
// through io/VolumeFileReader.h (phasecast_io_volumes), which lean binaries link alone.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/Progress.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace phasecast::io {

fusion::VolumeSequence readVolumeSequence(const std::filesystem::path& file, const Progress& progress = {});

// Progressive reading. `onHeader` gets the sequence as the file describes it (geometry, type,
// rescale, phases, ED/ES) with `frames` sized and every entry empty, before any voxel is read;
// then `onFrame(k, data)` is called for k = 0, 1, ... on the calling thread as each frame is
// read. The reader keeps no frame: what the callbacks do not keep is freed. NIfTI is read frame
// by frame (the file stores frame after frame: phase 0 arrives after 1/n of the inflate); every
// other format is read whole by readVolumeSequence first, then handed over the same way. Checks
// and throws as readVolumeSequence does; a throw after some frames leaves the caller to drop them.
struct FrameByFrame {
    std::function<void(const fusion::VolumeSequence& header)> onHeader;
    std::function<void(std::size_t k, fusion::FrameData frame)> onFrame;
    fusion::FrameBufferSource buffers;  // NIfTI: where each frame's buffer comes from (may be empty)
};
void readVolumeFrameByFrame(const std::filesystem::path& file, const FrameByFrame& to, const Progress& progress = {});

// The format name readVolumeSequence would use ("NIfTI", "MetaImage", "NRRD", "VTK image",
// "PLUS sequence (MetaImage)", "PLUS sequence (NRRD)"), or "" when none.
std::string volumeFormatOf(const std::filesystem::path& file);

}  // namespace phasecast::io
