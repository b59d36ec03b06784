// The static transforms of a PLUS device-set configuration (XML):
// <CoordinateDefinitions><Transform From="Image" To="Probe" Matrix="16 numbers"/>, the spatial
// calibration ImageToProbe among them (pixels -> mm, so its linear part is a scale of about
// 0.08 times a rotation). Parsed with VTK's XML parser (expat).
#pragma once

#include "fusion/Math.h"

#include <filesystem>
#include <map>
#include <string>

namespace phasecast::io {

// Transforms by PLUS name ("ImageToProbe" -> probeFromImage). Throws InputError for broken XML,
// a missing CoordinateDefinitions element or a malformed or non-invertible matrix.
std::map<std::string, dmat4> readPlusCoordinateDefinitions(const std::filesystem::path& file);

}  // namespace phasecast::io
