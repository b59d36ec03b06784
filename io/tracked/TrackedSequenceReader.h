// PLUS sequence files (.igs.mha, .seq.mha, .igs.nrrd) as fusion::TrackedSequence: the frames,
// and from the header's per-frame fields (Seq_Frame0000_ProbeToTrackerTransform = 16 numbers,
// ..._ProbeToTrackerTransformStatus = OK, ..._Timestamp, ..._ImageStatus, in NRRD ..._Status) the named
// transforms, their statuses and the timestamps. The calibration ImageToProbe is not per frame:
// it comes from the PLUS device-set XML (all its CoordinateDefinitions) or a transform file.
#pragma once

#include "fusion/TrackedSequence.h"
#include "io/Progress.h"
#include "io/VolumeFileReader.h"  // isTrackedSequenceName

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace phasecast::io {

struct TrackedSequenceOptions {
    // PLUS device-set XML, or a 4x4 matrix file / ITK transform file holding probeFromImage
    // (an ITK file's movingFromFixed is taken as is). Empty: no static transforms.
    std::filesystem::path calibration;
    double heartRateBpm = 0.0;         // > 0: frame phases from timestamps and heart rate
    std::vector<double> rPeakSeconds;  // >= 2 peaks: frame phases from timestamps and R peaks
};

fusion::TrackedSequence readTrackedSequence(const std::filesystem::path& file, const TrackedSequenceOptions& options = {},
                                            const Progress& progress = {});

// The tracking of a PLUS sequence opened as a plain image sequence (`render` or `view` of the
// file alone): its header's per-frame fields checked as readTrackedSequence checks them, so that
// a bad transform is refused there as `info` refuses it, never drawn untracked without a word.
void checkTrackedFields(const std::filesystem::path& file, std::size_t frameCount);

// The per-frame part, from header key/values already read (exposed for tests and fuzzing).
void parseTrackedFields(const std::vector<std::pair<std::string, std::string>>& fields, std::size_t frameCount,
                        const std::filesystem::path& file, fusion::TrackedSequence& out);

}  // namespace phasecast::io
