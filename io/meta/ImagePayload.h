// The binary part of raw-data image formats (MetaImage, NRRD): reading exactly the number of
// bytes a header promises (more is noted, less refused), from an offset of the header file or from a separate data file,
// plain or zlib/gzip-compressed, and converting the stored sample type to one the scene holds.
// Every size is checked against the file before memory is committed: a compressed stream's
// output buffer grows with what it actually inflates to, never to what a header claims.
#pragma once

#include "fusion/VolumeSequence.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace phasecast::io {

// Sample types as stored on disk. Wider types than the scene holds become Float32.
enum class StoredType { UInt8, Int8, UInt16, Int16, UInt32, Int32, UInt64, Int64, Float32, Float64 };

std::size_t storedTypeSize(StoredType type);
fusion::ScalarType sceneTypeOf(StoredType type);

enum class Compression { None, Deflate };  // Deflate: zlib or gzip wrapper, detected

struct PayloadSource {
    std::filesystem::path file;   // where the bytes are
    std::uint64_t offset = 0;     // first byte of the data in that file
    Compression compression = Compression::None;
    std::uint64_t compressedBytes = 0;  // 0 = up to the end of the file
};

// Reads `expectedBytes` of image data. `header` and `sizeField` name the file and field an
// error blames for a size disagreement (the header that promised the size). Less data is
// refused; more is left unread with a note in `notes` (io/TrailingData.h: one rule for every
// format).
std::vector<std::byte> readPayload(const PayloadSource& source, std::uint64_t expectedBytes, const std::filesystem::path& header,
                                   const std::string& sizeField, std::vector<std::string>* notes = nullptr);

// Converts samples in place or into a new buffer of sceneTypeOf(type), swapping byte order
// when the data is big-endian.
std::vector<std::byte> toSceneSamples(std::vector<std::byte> stored, StoredType type, bool bigEndian);

// Checks a header's image size against io::MaxImageBytes; throws InputError on overflow.
std::uint64_t checkedImageBytes(const std::vector<std::uint64_t>& sizes, std::size_t sampleBytes,
                                const std::filesystem::path& file, const std::string& field);

}  // namespace phasecast::io
