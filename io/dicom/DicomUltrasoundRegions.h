// The ultrasound modules of a DICOM cine that calibrate it in space and time: the Sequence of
// Ultrasound Regions (0018,6011) — each region's pixel bounds, spatial format, data type,
// physical units and physical delta per pixel — and the R Wave Time Vector (0018,6060) with the
// Heart Rate (0018,1088), which place the frames in the cardiac cycle by R peak (phase 0 at R,
// end-diastole, as the MR's cycle starts), so that echo and MR stay in step. The one parser of
// (0018,6011): the header reader (DicomHeader) takes its regions and pixel size from here.
#pragma once

#include "fusion/FanDetection.h"
#include "fusion/VolumeSequence.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gdcm {
class DataSet;
}

namespace phasecast::io {

// Codes of the US Region Calibration module (PS3.3 C.8.5.5) that phasecast tests for.
namespace us_region {
constexpr int SpatialFormat2D = 1;    // (0018,6012) "2D" (tissue or colour flow image)
constexpr int DataTypeTissue = 1;     // (0018,6014) "Tissue"
constexpr int UnitsCm = 3;            // (0018,6024/6026) "cm"
constexpr int UnitsSeconds = 4;       // "seconds"
}  // namespace us_region

struct UltrasoundRegion {
    fusion::PixelBox bounds;  // (0018,6018) Min X0, (0018,601A) Min Y0, (0018,601C) Max X1, (0018,601E) Max Y1
    int spatialFormat = 0;    // (0018,6012): 1 = 2D, 2 = M-mode, 3 = spectral, 4 = wave form, ...
    int dataType = 0;         // (0018,6014): 1 = tissue, 2 = colour flow, 3 = PW spectral, ...
    int unitsX = 0, unitsY = 0;  // (0018,6024/6026): 3 = cm, 4 = seconds, ...
    double deltaX = 0.0, deltaY = 0.0;  // (0018,602C/602E): physical units per pixel
};

struct UltrasoundCineFields {
    std::vector<UltrasoundRegion> regions;
    std::vector<double> rWaveTimesMs;       // (0018,6060), from the start of the cine
    double heartRateBpm = 0.0;              // (0018,1088)
    double frameTimeMs = 0.0;               // (0018,1063)
    std::vector<double> frameTimeVectorMs;  // (0018,1065)
};

// The regions of (0018,6011) in a data set read by GDCM, in their order (empty without the
// sequence). Throws InputError naming the item and tag when a region's bounds are missing or
// reversed (they are type 1) or a Physical Delta is not finite.
std::vector<UltrasoundRegion> parseUltrasoundRegions(const gdcm::DataSet& dataSet, const std::filesystem::path& file);

// Reads the fields from the header (up to the pixel data). Throws InputError naming the tag when
// a present field is malformed (a region with bounds reversed, a non-finite delta).
UltrasoundCineFields readUltrasoundCineFields(const std::filesystem::path& file);

// The 2D region (or one of no stated format) whose two axes are in cm with positive deltas: the
// one that gives the pixel size (mm = 10 * delta). The first such, as the regions are listed.
std::optional<UltrasoundRegion> calibratingRegion(const std::vector<UltrasoundRegion>& regions);

// The region that holds the 2D image (the fan): the first of spatial format 2D and data type
// tissue, else the first of format 2D, whatever its units. Its bounds are where a fan search
// starts (fusion::FanDetectionOptions::searchBox); nothing when no region is 2D.
std::optional<UltrasoundRegion> imageRegion(const std::vector<UltrasoundRegion>& regions);

// The pixel size in mm of a region in cm (a calibratingRegion): x between columns, y between rows.
inline dvec2 regionPixelMm(const UltrasoundRegion& region) { return dvec2(10.0 * region.deltaX, 10.0 * region.deltaY); }

// Frame phases by R peak: with two or more R-wave times, phase 0 at each and linear to the next
// (the nearest R-R interval extended before the first and after the last); with one, the R-R
// interval is 60000 / heart rate. Frames of several beats keep their own beat's phase. Empty
// when the fields give neither.
std::vector<double> rWavePhases(const UltrasoundCineFields& fields, int frameCount);

// The hook of the DICOM cine reader: phases by R wave when the file has them, and the note of
// where the pixel scale came from. Returns that note ("Sequence of Ultrasound Regions (0018,6011)
// region 1: 0.300 x 0.300 mm per pixel", or a warning that the image has no scale).
std::string applyUltrasoundCineFields(const UltrasoundCineFields& fields, fusion::VolumeSequence& sequence,
                                      const std::filesystem::path& file);

}  // namespace phasecast::io
