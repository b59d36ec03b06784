// Measurements as 3D Slicer markups files (.mrk.json, Slicer's markups schema v1.0.x): a
// distance is a "Line" markup (2 control points), an angle an "Angle" markup (3, the angle at
// the second), with Slicer's "measurements" entry ("length" in mm, "angle" in deg) written with
// the value. Read in LPS mm whatever the file's coordinateSystem (LPS or RAS) and
// coordinateUnits (mm or um); written LPS, mm. A measurement kept per phase is one markup per
// phase named "NAME [phase P]" (Slicer loads each as a node of that name; phasecast groups them
// back into one measurement). Other markup types (Fiducial, Curve, Plane, ROI) are skipped,
// and so are lines and angles Slicer saved before all their points were placed.
#pragma once

#include "fusion/Measurements.h"
#include "fusion/Scene.h"
#include "io/output/OutputFile.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace phasecast::io {

// Bounds checked before the file is parsed (bytes) and while reading (markups).
inline constexpr std::uintmax_t MaxMarkupsFileBytes = 16u << 20;
inline constexpr std::size_t MaxMarkupsPerFile = 10000;

// Every Line and Angle markup of the file, grouped per phase by name. Throws InputError naming
// the file and the JSON pointer of a malformed field.
std::vector<fusion::Measurement> readMeasurementMarkups(const std::filesystem::path& file);
// The measurements of markups files (`render`/`export --markups`) added to the scene's, in
// order. Throws InputError naming the file where a name is already a measurement (of the scene
// or an earlier file) or where the scene would hold more than fusion::MaxMeasurements.
void addMeasurementMarkups(fusion::Scene& scene, const std::vector<std::filesystem::path>& files);
// One markup per measurement (per phase set, for a per-phase one). Throws std::invalid_argument
// for a measurement that validateMeasurement refuses.
// The file's text, as writeMeasurementMarkups writes it.
std::string measurementMarkupsText(const std::vector<fusion::Measurement>& measurements);
void writeMeasurementMarkups(const std::vector<fusion::Measurement>& measurements, const std::filesystem::path& file,
                             Overwrite overwrite);

}  // namespace phasecast::io
