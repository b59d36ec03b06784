// Per-phase registrations as a small JSON file, read into fusion::Registration:
//
//   { "format": "phasecast-phase-transforms", "version": 1,
//     "transforms": [ { "phase": 0.0, "referenceFromModality": [[r0], [r1], [r2], [r3]] },
//                     { "phase": 0.5, "itk": "phase50.tfm" } ] }
//
// Each entry holds either a 4x4 matrix written row by row, mapping the modality's world into the
// reference world, or the name of an ITK transform file (relative to the JSON) from a
// registration with the reference as the FIXED image: it is inverted (fixedFromMoving). Phases
// ascend in [0,1).
#pragma once

#include "fusion/Registration.h"
#include "io/output/OutputFile.h"

#include <filesystem>

namespace phasecast::io {

fusion::Registration readPhaseTransformList(const std::filesystem::path& file);
void writePhaseTransformList(const fusion::Registration& registration, const std::filesystem::path& file, Overwrite overwrite);

}  // namespace phasecast::io
