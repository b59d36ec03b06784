// Where fan detection looks in a cine file: the 2D tissue region of a DICOM cine's Sequence of
// Ultrasound Regions (0018,6011) (Region Location Min/Max X0 Y0 X1 Y1), so that the burnt-in
// text, the ECG trace and colour bars beside it stay out of the sector; the whole image for
// other files. Reads io/dicom's region fields, nothing more.
#pragma once

#include "fusion/FanDetection.h"
#include "fusion/Scene.h"

#include <filesystem>

namespace phasecast::io {

// The bounds of io::imageRegion (the first 2D tissue region, else the first 2D region); empty (x1 < x0: the whole image) for a file without regions, a file that is
// not DICOM, or malformed region fields (the reader reports those).
fusion::PixelBox fanSearchBox(const std::filesystem::path& file);

// Detects the plane's fan (fusion::detectFan) on its images as shown (their scale, so that the
// radii in mm fit them), inside fanSearchBox(layer.source), and makes it the plane's sector.
// False, leaving the plane as it was, when no fan is found.
bool detectPlaneFan(fusion::PlaneLayer& layer);

}  // namespace phasecast::io
