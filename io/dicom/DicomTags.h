// The DICOM tags the readers use, and how errors name them: "(0018,1060) Trigger Time".
// Internal to io/ (includes GDCM).
#pragma once

#include <gdcmTag.h>

#include <string>

namespace phasecast::io {

namespace tags {
inline const gdcm::Tag SopClassUid{0x0008, 0x0016};
inline const gdcm::Tag Modality{0x0008, 0x0060};
inline const gdcm::Tag SliceThickness{0x0018, 0x0050};
inline const gdcm::Tag SpacingBetweenSlices{0x0018, 0x0088};
inline const gdcm::Tag CineRate{0x0018, 0x0040};
inline const gdcm::Tag TriggerTime{0x0018, 0x1060};
inline const gdcm::Tag NominalInterval{0x0018, 0x1062};
inline const gdcm::Tag FrameTime{0x0018, 0x1063};
inline const gdcm::Tag FrameTimeVector{0x0018, 0x1065};
inline const gdcm::Tag HeartRate{0x0018, 0x1088};
inline const gdcm::Tag ImagerPixelSpacing{0x0018, 0x1164};
inline const gdcm::Tag SeriesInstanceUid{0x0020, 0x000e};
inline const gdcm::Tag InstanceNumber{0x0020, 0x0013};
inline const gdcm::Tag ImagePosition{0x0020, 0x0032};
inline const gdcm::Tag ImageOrientation{0x0020, 0x0037};
inline const gdcm::Tag TemporalPositionIdentifier{0x0020, 0x0100};
inline const gdcm::Tag SamplesPerPixel{0x0028, 0x0002};
inline const gdcm::Tag PhotometricInterpretation{0x0028, 0x0004};
inline const gdcm::Tag NumberOfFrames{0x0028, 0x0008};
inline const gdcm::Tag Rows{0x0028, 0x0010};
inline const gdcm::Tag Columns{0x0028, 0x0011};
inline const gdcm::Tag PixelSpacing{0x0028, 0x0030};
inline const gdcm::Tag BitsAllocated{0x0028, 0x0100};
inline const gdcm::Tag RescaleIntercept{0x0028, 0x1052};
inline const gdcm::Tag RescaleSlope{0x0028, 0x1053};
inline const gdcm::Tag PixelData{0x7fe0, 0x0010};
}  // namespace tags

// "(GGGG,EEEE) Name" with the name from GDCM's data dictionary.
std::string tagName(const gdcm::Tag& tag);

}  // namespace phasecast::io
