// Writers for a round trip through 3D Slicer and PLUS: a volume sequence as a Slicer sequence
// (.seq.nrrd: a list axis first with kinds, the frames' times as Slicer's "axis 0 index values")
// and a plane's frames with their poses as a PLUS sequence metafile (.igs.mha: per-frame
// ImageToReference transforms, timestamps and statuses). Both written through the output module
// (io/output/OutputFile.h): a target that exists without Overwrite::Yes, a link, a folder or one
// of the command's inputs is refused, and a failed write leaves nothing; both are OutputError.
// Samples keep their type. A rescale (physical = raw * slope + intercept) goes into a .seq.nrrd as
// the key/value pairs of NrrdHeader.h, which readNrrd applies (Slicer shows the stored values); a PLUS file
// has no place for one, and its rescaled samples are written as float32 physical values. Read
// back by readVolumeSequence / readTrackedSequence.
//
// Frame times: frame k at framePhases[k] * cycleMs (ms in the .seq.nrrd, s in the PLUS file).
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/output/OutputFile.h"

#include <filesystem>
#include <vector>

namespace phasecast::io {

// Frame k's time is framePhases[k] * cycleMs (written in ms): the reader's cine rule gives the
// phases back when they are evenly spaced from 0 (a scene file keeps any others exactly).
void writeSlicerSequence(const fusion::VolumeSequence& sequence, const std::filesystem::path& file, double cycleMs,
                         Overwrite overwrite);

// worldFromImage: one matrix per frame (or one for all) mapping the PLUS Image frame (pixel
// column, row, 0) into the world, written as Seq_FrameNNNN_ImageToReferenceTransform.
// Timestamps are framePhases[k] * cycleMs / 1000 s.
void writePlusSequence(const fusion::VolumeSequence& images, const std::vector<dmat4>& worldFromImage,
                       const std::filesystem::path& file, double cycleMs, Overwrite overwrite);

}  // namespace phasecast::io
