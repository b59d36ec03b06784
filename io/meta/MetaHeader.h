// The text header of a MetaImage file (.mha, .mhd): `Key = Value` lines up to and including
// ElementDataFile, kept in file order with the byte offset where the data starts. PLUS
// sequence metafiles add their per-frame fields (Seq_Frame0000_...) to the same header.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace phasecast::io {

struct MetaHeader {
    std::vector<std::pair<std::string, std::string>> fields;  // keys and values, trimmed
    std::size_t dataOffset = 0;  // first byte after the ElementDataFile line

    // The value of a key (keys compare case-insensitively, as metaio does), or nullptr.
    const std::string* find(std::string_view key) const;
};

// Largest header accepted: PLUS sequences of thousands of frames stay well below it.
constexpr std::size_t MaxMetaHeaderBytes = 64u << 20;

// Parses header text (it must contain the ElementDataFile line; anything after it is ignored).
// Throws InputError naming `file` and the line's key.
MetaHeader parseMetaHeader(std::string_view text, const std::filesystem::path& file);

// Reads the header from the start of a file, without reading the image data.
MetaHeader readMetaHeader(const std::filesystem::path& file);

}  // namespace phasecast::io
