// Per-frame facts of a multi-frame DICOM object: the functional groups of an enhanced object
// (Enhanced MR/CT/US Image and Volume storage: Plane Position/Orientation, Pixel Measures,
// Cardiac Synchronization, Frame Content with Temporal Position and Dimension Index, Pixel Value
// Transformation), or the Grid Frame Offset Vector (3004,000C) of a classic multi-frame object
// whose frames are slices. Internal to io/ (includes GDCM).
#pragma once

#include "io/dicom/DicomHeader.h"

#include <gdcmDataSet.h>

namespace phasecast::io {

// One entry per frame; empty when the object has neither per-frame groups nor a grid offset
// vector. `source` says which of the two it was. Throws InputError for malformed values or a
// count that does not match Number of Frames.
std::vector<DicomFrameInfo> readFrameInfo(const gdcm::DataSet& ds, int frames, const std::filesystem::path& file,
                                          std::string& source);

}  // namespace phasecast::io
