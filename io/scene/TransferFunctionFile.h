// Transfer-function files (`*.tf.json`, docs/FILE_FORMATS.md): one volume transfer function as
// its control points and unit distance, saved from the viewer's transfer-function panel and
// loaded into any volume layer. The control points are read by the same function the scene
// file's inline "points" use.
#pragma once

#include "fusion/TransferFunction.h"
#include "io/output/OutputFile.h"
#include "io/JsonFields.h"

#include <filesystem>
#include <string>

namespace phasecast::io {

inline constexpr const char* TransferFunctionFormatName = "phasecast-transfer-function";
inline constexpr int TransferFunctionFormatVersion = 1;

// Reads `key` of `owner` as control points ([{"value": v, "rgba": [r, g, b, opacity]}, ...]):
// ascending values, components in [0,1], at least two points over a non-empty range.
std::vector<fusion::ControlPoint> readControlPoints(JsonObject& owner, const std::string& key);

// Throws InputError (file, JSON path, what was expected); no half-read function escapes.
fusion::TransferFunction readTransferFunctionFile(const std::filesystem::path& file);
void writeTransferFunctionFile(const fusion::TransferFunction& tf, const std::filesystem::path& file,
                               Overwrite overwrite = Overwrite::Yes);
std::string transferFunctionToJsonText(const fusion::TransferFunction& tf);

}  // namespace phasecast::io
