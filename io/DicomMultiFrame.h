// A multi-frame DICOM object whose frames are slices (enhanced MR/CT/US with per-frame
// positions, or a classic object with a Grid Frame Offset Vector) as a volume, or as a volume
// per cardiac phase when each position holds several frames (an enhanced cine). Internal to io/.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/DicomObject.h"

namespace phasecast::io {

// True when the object's frames make a stack (more than one position) or, at one position, are
// timed by per-frame trigger delays: readDicomMultiFrameStack reads it.
bool isMultiFrameStack(const DicomHeader& header);

// Sorts the frames by position along the normal (the slices) and, at each position, by Nominal
// Cardiac Trigger Delay Time, else Temporal Position Index, else Dimension Index Values, else
// frame order (the phases); every position must hold one frame per phase. Throws InputError.
fusion::VolumeSequence readDicomMultiFrameStack(DicomObject object);

}  // namespace phasecast::io
