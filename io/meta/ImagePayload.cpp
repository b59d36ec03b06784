#include "io/meta/ImagePayload.h"

#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/TrailingData.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <limits>

namespace phasecast::io {

std::size_t storedTypeSize(StoredType t) {
    switch (t) {
    case StoredType::UInt8:
    case StoredType::Int8: return 1;
    case StoredType::UInt16:
    case StoredType::Int16: return 2;
    case StoredType::UInt32:
    case StoredType::Int32:
    case StoredType::Float32: return 4;
    case StoredType::UInt64:
    case StoredType::Int64:
    case StoredType::Float64: return 8;
    }
    return 1;
}

fusion::ScalarType sceneTypeOf(StoredType t) {
    switch (t) {
    case StoredType::UInt8: return fusion::ScalarType::UInt8;
    case StoredType::Int8: return fusion::ScalarType::Int8;
    case StoredType::UInt16: return fusion::ScalarType::UInt16;
    case StoredType::Int16: return fusion::ScalarType::Int16;
    default: return fusion::ScalarType::Float32;
    }
}

std::uint64_t checkedImageBytes(const std::vector<std::uint64_t>& sizes, std::size_t sampleBytes,
                                const std::filesystem::path& file, const std::string& field) {
    std::uint64_t bytes = sampleBytes;
    for (std::uint64_t s : sizes) {
        if (s == 0) throw InputError(file, field, "every size must be at least 1");
        if (bytes > MaxImageBytes / s)
            throw InputError(file, field, "the image would need more than the limit of " +
                                              std::to_string(MaxImageBytes >> 30) + " GiB");
        bytes *= s;
    }
    return bytes;
}

namespace {

std::vector<std::byte> readPlain(std::ifstream& in, const PayloadSource& src, std::uint64_t available, std::uint64_t expected,
                                 const std::filesystem::path& header, const std::string& field, std::vector<std::string>* notes) {
    if (available < expected)
        throw InputError(header, field, "the header's sizes need " + std::to_string(expected) + " bytes of data but " +
                                            src.file.filename().string() + " holds " + std::to_string(available) +
                                            " (truncated file or wrong sizes)");
    noteTrailingData(notes, available - expected);
    std::vector<std::byte> out(expected);
    in.read(reinterpret_cast<char*>(out.data()), std::streamsize(expected));
    if (std::uint64_t(in.gcount()) != expected) throw InputError(src.file, "data", "read error");
    return out;
}

std::vector<std::byte> readDeflated(std::ifstream& in, const PayloadSource& src, std::uint64_t available, std::uint64_t expected,
                                    const std::filesystem::path& header, const std::string& field, std::vector<std::string>* notes) {
    std::uint64_t compressed = available;
    if (src.compressedBytes > 0) {
        if (src.compressedBytes > available)
            throw InputError(header, "CompressedDataSize", "says " + std::to_string(src.compressedBytes) +
                                                              " bytes but the file holds " + std::to_string(available) +
                                                              " (truncated file)");
        compressed = src.compressedBytes;
    }
    // Deflate cannot expand beyond about 1032:1; a header claiming more is lying.
    if (expected / 1032 > compressed + 1024)
        throw InputError(header, field, "the header's sizes (" + std::to_string(expected >> 20) +
                                            " MiB) cannot fit in a compressed stream of " + std::to_string(compressed) + " bytes");
    z_stream zs{};
    if (inflateInit2(&zs, 15 + 32) != Z_OK) throw InputError(src.file, "data", "cannot start zlib");
    struct End { z_stream* z; ~End() { inflateEnd(z); } } end{&zs};

    std::vector<std::byte> out;
    out.resize(std::size_t(std::min<std::uint64_t>(expected, std::max<std::uint64_t>(1 << 20, compressed * 4))));
    std::vector<unsigned char> chunk(1 << 16);
    std::uint64_t produced = 0, consumed = 0;
    int rc = Z_OK;
    while (rc != Z_STREAM_END) {
        if (zs.avail_in == 0) {
            if (consumed >= compressed) throw InputError(src.file, "data", "the compressed stream is cut short (truncated file)");
            const std::size_t n = std::size_t(std::min<std::uint64_t>(chunk.size(), compressed - consumed));
            in.read(reinterpret_cast<char*>(chunk.data()), std::streamsize(n));
            if (std::size_t(in.gcount()) != n) throw InputError(src.file, "data", "read error");
            consumed += n;
            zs.next_in = chunk.data();
            zs.avail_in = uInt(n);
        }
        if (produced == out.size()) {
            if (produced == expected) {
                // The stream still has data although the image is complete: probe one byte.
                unsigned char extra;
                zs.next_out = &extra;
                zs.avail_out = 1;
                rc = inflate(&zs, Z_NO_FLUSH);
                if (rc == Z_STREAM_END && zs.avail_out == 1) break;
                if (rc == Z_DATA_ERROR || rc == Z_NEED_DICT || rc == Z_MEM_ERROR)
                    throw InputError(src.file, "data", "the compressed stream is corrupt");
                if (zs.avail_out == 0) {
                    // More data than the image needs: kept out of the image, with a note (the
                    // rest of the stream is not inflated).
                    noteTrailingData(notes, 1, false);
                    break;
                }
                continue;
            }
            out.resize(std::size_t(std::min<std::uint64_t>(expected, std::uint64_t(out.size()) * 2)));
        }
        const std::uint64_t room = std::min<std::uint64_t>(out.size() - produced, 1u << 30);
        zs.next_out = reinterpret_cast<Bytef*>(out.data() + produced);
        zs.avail_out = uInt(room);
        rc = inflate(&zs, Z_NO_FLUSH);
        produced += room - zs.avail_out;
        if (rc == Z_DATA_ERROR || rc == Z_NEED_DICT || rc == Z_MEM_ERROR)
            throw InputError(src.file, "data", std::string("the compressed stream is corrupt") + (zs.msg ? std::string(" (") + zs.msg + ")" : ""));
        if (rc == Z_BUF_ERROR && zs.avail_in != 0 && zs.avail_out != 0)
            throw InputError(src.file, "data", "the compressed stream is corrupt");
    }
    if (produced != expected)
        throw InputError(header, field, "the header's sizes need " + std::to_string(expected) +
                                            " bytes but the compressed stream holds " + std::to_string(produced) +
                                            " (truncated data or wrong sizes)");
    return out;
}

}  // namespace

std::vector<std::byte> readPayload(const PayloadSource& src, std::uint64_t expected, const std::filesystem::path& header,
                                   const std::string& field, std::vector<std::string>* notes) {
    std::error_code ec;
    requireRegularFile(src.file, src.file == header ? "" : "data file");
    const std::uint64_t size = std::filesystem::file_size(src.file, ec);
    if (ec) throw InputError(src.file, "", "cannot read the file size");
    if (src.offset > size) throw InputError(header, field, "the header is longer than the file");
    std::ifstream in(src.file, std::ios::binary);
    if (!in) throw InputError(src.file, "", "cannot open");
    in.seekg(std::streamoff(src.offset));
    const std::uint64_t available = size - src.offset;
    return src.compression == Compression::None ? readPlain(in, src, available, expected, header, field, notes)
                                                : readDeflated(in, src, available, expected, header, field, notes);
}

namespace {
template <typename T> T load(const std::byte* p, bool swap) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    if (swap) {
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        std::reverse(b, b + sizeof(T));
        std::memcpy(&v, b, sizeof(T));
    }
    return v;
}

template <typename T> void widen(const std::vector<std::byte>& in, std::vector<std::byte>& out, bool swap) {
    const std::size_t n = in.size() / sizeof(T);
    out.resize(n * 4);
    for (std::size_t i = 0; i < n; ++i) {
        // Clamped: a double beyond float's range would be undefined behaviour to convert.
        const double d = double(load<T>(in.data() + i * sizeof(T), swap));
        const float f = d != d ? std::numeric_limits<float>::quiet_NaN()
                               : float(std::clamp(d, -double(std::numeric_limits<float>::max()),
                                                  double(std::numeric_limits<float>::max())));
        std::memcpy(out.data() + i * 4, &f, 4);
    }
}
}  // namespace

std::vector<std::byte> toSceneSamples(std::vector<std::byte> stored, StoredType type, bool bigEndian) {
    const bool swap = bigEndian != (std::endian::native == std::endian::big);
    const std::size_t size = storedTypeSize(type);
    switch (type) {
    case StoredType::UInt8:
    case StoredType::Int8: return stored;
    case StoredType::UInt16:
    case StoredType::Int16:
    case StoredType::Float32:
        if (swap)
            for (std::size_t i = 0; i + size <= stored.size(); i += size) std::reverse(stored.begin() + i, stored.begin() + i + size);
        return stored;
    default: break;
    }
    std::vector<std::byte> out;
    switch (type) {
    case StoredType::UInt32: widen<std::uint32_t>(stored, out, swap); break;
    case StoredType::Int32: widen<std::int32_t>(stored, out, swap); break;
    case StoredType::UInt64: widen<std::uint64_t>(stored, out, swap); break;
    case StoredType::Int64: widen<std::int64_t>(stored, out, swap); break;
    case StoredType::Float64: widen<double>(stored, out, swap); break;
    default: break;
    }
    return out;
}

}  // namespace phasecast::io
