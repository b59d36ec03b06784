// The frame timestamps of a PLUS sequence header (Seq_FrameNNNN_Timestamp, seconds), for the
// MetaImage and NRRD readers (a PLUS sequence opened as a volume sequence) and the tracked
// sequence reader alike, and the cine phases they give.
#pragma once

#include "fusion/VolumeSequence.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace phasecast::io {

// One timestamp per frame, or none when no frame has one. Throws InputError for a frame number
// that is not a number or lies beyond frameCount, a value that is not a number, and a frame
// without a timestamp where others have one (the image would hold more frames than the header
// describes).
std::vector<double> sequenceTimestamps(const std::vector<std::pair<std::string, std::string>>& fields, std::size_t frameCount,
                                       const std::filesystem::path& file);

// Frame phases from strictly increasing timestamps (at least two): the cine rule over the
// frames' times since the first (one cycle over the sequence, assumed: io/FramePhases.h
// assignCinePhases), and frameTimeMs their mean step. Other timestamps leave the sequence as it is.
void applySequenceTimestamps(fusion::VolumeSequence& sequence, const std::vector<double>& timestampsSeconds);

}  // namespace phasecast::io
