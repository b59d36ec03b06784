#include "io/NiftiHeaderCheck.h"

#include "io/InputError.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>

namespace phasecast::io {

namespace {

template <typename T> T swapped(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&v, b, sizeof(T));
    return v;
}

template <typename T> T field(const unsigned char* h, std::size_t offset, bool swap) {
    T v;
    std::memcpy(&v, h + offset, sizeof(T));
    return swap ? swapped(v) : v;
}

int bitsOf(int datatype) {
    switch (datatype) {
    case 2: return 8;      // uint8
    case 256: return 8;    // int8
    case 4: return 16;     // int16
    case 512: return 16;   // uint16
    case 8: return 32;     // int32
    case 768: return 32;   // uint32
    case 16: return 32;    // float32
    case 64: return 64;    // float64
    case 128: return 24;   // rgb24
    case 2304: return 32;  // rgba32
    default: return 0;
    }
}

}  // namespace

NiftiHeaderSummary checkNiftiHeader(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file, "", "no such file");
    const std::uint64_t fileSize = std::filesystem::file_size(file, ec);

    unsigned char h[348];
    NiftiHeaderSummary s;
    {
        gzFile gz = gzopen(file.string().c_str(), "rb");
        if (!gz) throw InputError(file, "", "cannot open");
        const int n = gzread(gz, h, sizeof h);
        int err = 0;
        gzerror(gz, &err);
        s.compressed = gzdirect(gz) == 0;
        gzclose(gz);
        if (n != int(sizeof h) || err < 0)
            throw InputError(file, "header", "file ends (or its compressed stream breaks) inside the 348-byte NIfTI header");
    }
    int sizeofHdr = field<int>(h, 0, false);
    if (sizeofHdr != 348) {
        if (swapped(sizeofHdr) != 348) throw InputError(file, "sizeof_hdr", "expected 348 (not a NIfTI-1 file)");
        s.swapped = true;
    }
    const char* magic = reinterpret_cast<const char*>(h + 344);
    if (std::memcmp(magic, "n+1\0", 4) != 0 && std::memcmp(magic, "ni1\0", 4) != 0)
        throw InputError(file, "magic", "expected \"n+1\" or \"ni1\"");
    if (std::memcmp(magic, "ni1\0", 4) == 0)
        throw InputError(file, "magic", "a separate .hdr/.img pair is not supported; convert to .nii");

    for (int i = 0; i < 8; ++i) s.dims[i] = field<short>(h, 40 + 2 * i, s.swapped);
    for (int i = 0; i < 8; ++i) s.pixdim[i] = field<float>(h, 76 + 4 * i, s.swapped);
    s.datatype = field<short>(h, 70, s.swapped);
    s.bitpix = field<short>(h, 72, s.swapped);
    s.voxOffset = field<float>(h, 108, s.swapped);
    s.xyztUnits = h[123];

    if (s.dims[0] < 1 || s.dims[0] > 7) throw InputError(file, "dim[0]", "expected 1 to 7 dimensions, found " + std::to_string(s.dims[0]));
    std::uint64_t voxels = 1;
    for (int i = 1; i <= s.dims[0]; ++i) {
        if (s.dims[i] < 1) throw InputError(file, "dim[" + std::to_string(i) + "]", "must be at least 1, found " + std::to_string(s.dims[i]));
        // Checked before multiplying: seven 16-bit dims can wrap a 64-bit count to zero.
        if (voxels > MaxImageBytes / std::uint64_t(s.dims[i]))
            throw InputError(file, "dim", "the header's dimensions need more than the limit of " +
                                              std::to_string(MaxImageBytes >> 20) + " MiB");
        voxels *= std::uint64_t(s.dims[i]);
    }
    for (int i = 6; i <= s.dims[0]; ++i)
        if (s.dims[i] > 1) throw InputError(file, "dim[" + std::to_string(i) + "]", "dimensions beyond time and vector are not supported");
    for (int i = 1; i <= std::min(3, s.dims[0]); ++i)
        if (!(std::isfinite(s.pixdim[i]) && s.pixdim[i] > 0.0))
            throw InputError(file, "pixdim[" + std::to_string(i) + "]", "spacing must be positive and finite");
    const int bits = bitsOf(s.datatype);
    if (bits == 0) throw InputError(file, "datatype", "unsupported NIfTI datatype code " + std::to_string(s.datatype));
    if (s.bitpix != bits)
        throw InputError(file, "bitpix", "is " + std::to_string(s.bitpix) + " but datatype " + std::to_string(s.datatype) + " has " + std::to_string(bits));
    if (!(std::isfinite(s.voxOffset) && s.voxOffset >= 348.0))
        throw InputError(file, "vox_offset", "must be at least 348");
    s.dataBytes = voxels * std::uint64_t(bits / 8);
    if (voxels > (MaxImageBytes / 8) || s.dataBytes > MaxImageBytes)
        throw InputError(file, "dim", "the header's dimensions need " + std::to_string(s.dataBytes >> 20) +
                                          " MiB, more than the limit of " + std::to_string(MaxImageBytes >> 20) + " MiB");
    const std::uint64_t needed = std::uint64_t(s.voxOffset) + s.dataBytes;
    if (!s.compressed) {
        if (fileSize < needed)
            throw InputError(file, "dim", "the header's dimensions need " + std::to_string(needed) +
                                              " bytes but the file holds " + std::to_string(fileSize));
    } else {
        // The gzip trailer holds the uncompressed size modulo 2^32.
        std::ifstream in(file, std::ios::binary);
        unsigned char t[4] = {0, 0, 0, 0};
        if (fileSize >= 18) {
            in.seekg(std::streamoff(fileSize - 4));
            in.read(reinterpret_cast<char*>(t), 4);
        }
        const std::uint32_t isize = std::uint32_t(t[0]) | std::uint32_t(t[1]) << 8 | std::uint32_t(t[2]) << 16 | std::uint32_t(t[3]) << 24;
        if (needed < (1ull << 32) && isize < needed)
            throw InputError(file, "dim", "the header's dimensions need " + std::to_string(needed) +
                                              " bytes but the gzip stream holds " + std::to_string(isize) +
                                              " (truncated file or wrong dims)");
        // A compressed stream cannot expand beyond ~1032:1; anything beyond is a lie.
        if (needed / 1032 > fileSize + 1024)
            throw InputError(file, "dim", "the header's dimensions cannot fit in a compressed file of this size");
    }
    return s;
}

}  // namespace phasecast::io
