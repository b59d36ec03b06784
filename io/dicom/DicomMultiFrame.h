// A multi-frame DICOM object whose frames are slices (enhanced MR/CT/US with per-frame
// positions, or a classic object with a Grid Frame Offset Vector) as a volume, or as a volume
// per cardiac phase when each position holds several frames (an enhanced cine). Internal to io/.
#pragma once

#include "fusion/VolumeSequence.h"
#include "io/dicom/DicomObject.h"

namespace phasecast::io {

// The frames of one or several multi-frame objects to stack, each with what its functional
// groups say and a name for messages ("frame 3", "im2.dcm frame 3"). `header` (the first
// object's) gives the grid size, orientation and spacing defaults, rescale defaults and timing.
struct MultiFrameStack {
    DicomHeader header;
    std::vector<DicomFrameInfo> frames;
    std::vector<fusion::FrameData> pixels;  // one per frame, header.columns x header.rows
    std::vector<std::string> frameNames;
    fusion::ScalarType scalarType = fusion::ScalarType::UInt8;
    int components = 1;
    std::string source;  // for readingPath: "functional groups", "3 enhanced files", ...
};

// One object's frames as a stack (checks that the pixel data holds one frame per entry).
MultiFrameStack stackOf(DicomObject object);

// True when the object's frames make a stack (more than one position) or, at one position, are
// timed by per-frame trigger delays: readDicomMultiFrameStack reads it.
bool isMultiFrameStack(const DicomHeader& header);

// Sorts the frames by position along the normal (the slices) and, at each position, by Nominal
// Cardiac Trigger Delay Time, else Temporal Position Index, else Dimension Index Values, else
// frame order (the phases); every position must hold one frame per phase. Throws InputError.
fusion::VolumeSequence readDicomMultiFrameStack(DicomObject object);

// The same for frames gathered from any number of objects; `where` names the file or folder in
// messages about the whole stack.
fusion::VolumeSequence stackFrames(MultiFrameStack& stack, const std::filesystem::path& where);

}  // namespace phasecast::io
