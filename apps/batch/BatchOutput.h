// The files `phasecast batch` writes besides the pictures and movies (which renderScene writes
// through io/video/PngWriter and io/video/MovieWriter): done.json, shard records and summary.json, all
// through the one atomic write here, so that a kill never leaves half a JSON file.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace phasecast::app::batch {

// Writes the JSON (2-space indent) atomically, replacing an existing file of the batch's own.
// Throws io::InputError when it cannot be written.
void writeJsonFile(const std::filesystem::path& file, const nlohmann::ordered_json& value);

// The largest record read back (done.json of an item with tens of thousands of outputs is a
// few MiB).
inline constexpr std::uintmax_t MaxRecordBytes = 64u << 20;

// Reads a JSON file the batch wrote; nullopt when it is missing, a link, not a regular file,
// larger than MaxRecordBytes or not valid JSON (a record that cannot be read is one that was
// never finished).
std::optional<nlohmann::json> readJsonFile(const std::filesystem::path& file);

// Now, as the records write it: 2026-12-15T02:05:35Z.
std::string utcTimestamp();

}  // namespace phasecast::app::batch
