// What `phasecast info` prints about a file: one JSON object per file with stable keys
// (documented in docs/FILE_FORMATS.md, "info JSON"), and a human-readable rendering of it.
#pragma once

#include "io/tracked/TrackedSequenceReader.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace phasecast::io {

// Reads the file (any format readVolumeSequence reads; PLUS sequences also with their
// transforms) and describes it. With `voxel` = {i, j, k} or {i, j, k, frame} (index as stored),
// adds that voxel's physical values ("voxel"). Throws InputError for a bad file or a voxel
// outside the grid.
nlohmann::json describe(const std::filesystem::path& file, const TrackedSequenceOptions& options = {},
                        const std::vector<long long>& voxel = {});

// The same facts as lines of text for a terminal.
std::string describeText(const nlohmann::json& description);

}  // namespace phasecast::io
