// The header fields of one DICOM object that phasecast uses: identity, grid, geometry (LPS mm),
// timing and rescale, as plain values. Read through GDCM up to the pixel data, so a folder of
// slices can be sorted and checked before any pixels are decoded.
#pragma once

#include "fusion/Math.h"
#include "io/dicom/DicomUltrasoundRegions.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gdcm {
class DataSet;
}

namespace phasecast::io {

// What the functional groups of an enhanced multi-frame object say about one frame (each macro
// from the frame's own item, else from the shared one). Absent values stay empty.
struct DicomFrameInfo {
    std::optional<dvec3> position;         // (0020,9113) Plane Position > (0020,0032)
    std::optional<dvec3> rowDirection;     // (0020,9116) Plane Orientation > (0020,0037)
    std::optional<dvec3> columnDirection;
    std::optional<dvec2> pixelSpacing;     // (0028,9110) Pixel Measures > (0028,0030): x, y
    std::optional<double> triggerDelayMs;  // (0018,9118) Cardiac Synchronization > (0020,9153)
    std::optional<double> rrIntervalMs;    // (0018,9118) > (0020,9251) R-R Interval Time Nominal
    std::optional<long long> temporalPositionIndex;  // (0020,9111) Frame Content > (0020,9128)
    std::vector<long long> dimensionIndex;           // (0020,9111) > (0020,9157) Dimension Index Values
    std::optional<double> rescaleSlope, rescaleIntercept;  // (0028,9145) Pixel Value Transformation
    // Placed by Image Position/Orientation (Volume) (0020,9301)/(0020,9302) of an Enhanced US
    // Volume: in its Volume Frame of Reference, not the patient's.
    bool volumeFrameOfReference = false;
};

struct DicomHeader {
    std::filesystem::path file;
    std::string sopClassUid;     // (0008,0016)
    std::string modality;        // (0008,0060)
    std::string seriesUid;       // (0020,000E)
    int instanceNumber = 0;      // (0020,0013)
    std::optional<int> temporalPosition;  // (0020,0100) Temporal Position Identifier

    int rows = 0;                // (0028,0010)
    int columns = 0;             // (0028,0011)
    int frames = 1;              // (0028,0008) Number of Frames
    int samplesPerPixel = 1;     // (0028,0002)
    int bitsAllocated = 0;       // (0028,0100)
    std::string photometric;     // (0028,0004)
    bool hasPixelData = false;   // (7FE0,0010) present (only known after a full read)

    // Geometry. Absent values stay empty; for enhanced multi-frame objects they come from the
    // shared or first per-frame functional group.
    std::optional<dvec3> position;           // (0020,0032)
    std::optional<dvec3> rowDirection;       // (0020,0037) first triplet
    std::optional<dvec3> columnDirection;    // (0020,0037) second triplet
    std::optional<dvec2> pixelSpacing;       // x (between columns), y (between rows), mm
    std::string pixelSpacingSource;                  // the tag it came from
    // (0018,6011) Sequence of Ultrasound Regions, every region (bounds, format, units, deltas);
    // without Pixel Spacing, calibratingRegion() of these gives pixelSpacing.
    std::vector<UltrasoundRegion> ultrasoundRegions;
    double sliceThickness = 0.0;                     // (0018,0050)
    double spacingBetweenSlices = 0.0;               // (0018,0088)
    bool framePositionsVary = false;  // multi-frame whose frames are at different places
    // One entry per frame for an enhanced multi-frame object (Per-frame Functional Groups), or
    // for a classic one with a Grid Frame Offset Vector (positions only); else empty.
    std::vector<DicomFrameInfo> frameInfo;
    std::string frameInfoSource;  // "functional groups" or "(3004,000C) Grid Frame Offset Vector"

    // Timing (ms, bpm); 0 or empty when absent.
    std::optional<double> triggerTimeMs;   // (0018,1060)
    double nominalIntervalMs = 0.0;        // (0018,1062)
    double heartRateBpm = 0.0;             // (0018,1088)
    double frameTimeMs = 0.0;              // (0018,1063), else 1000 / (0018,0040) Cine Rate
    std::vector<double> frameTimeVectorMs; // (0018,1065)

    double rescaleSlope = 1.0;      // (0028,1053)
    double rescaleIntercept = 0.0;  // (0028,1052)

    bool isMultiFrame() const { return frames > 1; }
};

// Reads the header of a DICOM file (everything before the pixel data). Throws InputError when
// the file is not DICOM or a field this reader needs is malformed.
DicomHeader readDicomHeader(const std::filesystem::path& file);

// Parses the fields from a data set already read (by the pixel reader).
DicomHeader parseDicomHeader(const gdcm::DataSet& dataSet, const std::filesystem::path& file);

}  // namespace phasecast::io
