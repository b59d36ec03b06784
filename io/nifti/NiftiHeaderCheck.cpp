#include "io/nifti/NiftiHeaderCheck.h"

#include "io/InputError.h"
#include "io/InputFiles.h"

#include <zlib.h>

#include <climits>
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
    case 1024: return 64;  // int64
    case 1280: return 64;  // uint64
    case 16: return 32;    // float32
    case 64: return 64;    // float64
    case 128: return 24;   // rgb24
    case 2304: return 32;  // rgba32
    default: return 0;     // complex, float128, binary: not images phasecast shows
    }
}

// Byte offsets of the fields in the two header layouts (nifti1.h, nifti2.h).
struct Layout {
    bool wide;  // NIfTI-2: int64 dims and offsets, double floats
    std::size_t dim, pixdim, datatype, bitpix, voxOffset, sclSlope, sclInter, qformCode, sformCode, quatern, srow, xyztUnits;
};
constexpr Layout Nifti1{false, 40, 76, 70, 72, 108, 112, 116, 252, 254, 256, 280, 123};
constexpr Layout Nifti2{true, 16, 104, 12, 14, 168, 176, 184, 344, 348, 352, 400, 500};

void readFields(const unsigned char* h, const Layout& l, NiftiHeaderSummary& s) {
    const bool sw = s.swapped;
    const auto real = [&](std::size_t offset, int i) {
        return l.wide ? field<double>(h, offset + 8 * i, sw) : double(field<float>(h, offset + 4 * i, sw));
    };
    for (int i = 0; i < 8; ++i)
        s.dims[i] = l.wide ? field<std::int64_t>(h, l.dim + 8 * i, sw) : field<std::int16_t>(h, l.dim + 2 * i, sw);
    for (int i = 0; i < 8; ++i) s.pixdim[i] = real(l.pixdim, i);
    s.datatype = field<std::int16_t>(h, l.datatype, sw);
    s.bitpix = field<std::int16_t>(h, l.bitpix, sw);
    const double offset = l.wide ? double(field<std::int64_t>(h, l.voxOffset, sw)) : real(l.voxOffset, 0);
    s.voxOffset = std::isfinite(offset) && offset >= 0.0 && offset < 1e15 ? std::uint64_t(offset) : 0;
    s.sclSlope = real(l.sclSlope, 0);
    s.sclInter = real(l.sclInter, 0);
    s.qformCode = l.wide ? field<std::int32_t>(h, l.qformCode, sw) : field<std::int16_t>(h, l.qformCode, sw);
    s.sformCode = l.wide ? field<std::int32_t>(h, l.sformCode, sw) : field<std::int16_t>(h, l.sformCode, sw);
    for (int i = 0; i < 3; ++i) s.quatern[i] = real(l.quatern, i);
    for (int i = 0; i < 3; ++i) s.qoffset[i] = real(l.quatern, 3 + i);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) s.srow[r][c] = real(l.srow, 4 * r + c);
    s.xyztUnits = l.wide ? field<std::int32_t>(h, l.xyztUnits, sw) : h[l.xyztUnits];
}

// The first bytes of the (decompressed) file: enough for either header.
std::size_t readHeaderBytes(const std::filesystem::path& file, unsigned char (&h)[540], bool& compressed) {
    gzFile gz = gzopen(file.string().c_str(), "rb");
    if (!gz) throw InputError(file, "", "cannot open");
    const int n = gzread(gz, h, sizeof h);
    int err = 0;
    gzerror(gz, &err);
    compressed = gzdirect(gz) == 0;
    gzclose(gz);
    if (n < 348 || err < 0)
        throw InputError(file, "header", "file ends (or its compressed stream breaks) inside the 348-byte NIfTI header");
    return std::size_t(n);
}

void checkSizes(const std::filesystem::path& file, std::uint64_t fileSize, NiftiHeaderSummary& s) {
    const std::int64_t headerBytes = s.version == 2 ? 540 : 348;
    if (s.dims[0] < 1 || s.dims[0] > 7) throw InputError(file, "dim[0]", "expected 1 to 7 dimensions, found " + std::to_string(s.dims[0]));
    std::uint64_t voxels = 1;
    for (int i = 1; i <= s.dims[0]; ++i) {
        if (s.dims[i] < 1) throw InputError(file, "dim[" + std::to_string(i) + "]", "must be at least 1, found " + std::to_string(s.dims[i]));
        if (s.dims[i] > INT_MAX) throw InputError(file, "dim[" + std::to_string(i) + "]", "more than 2^31 - 1 voxels along one axis");
        // Checked before multiplying: seven dims can wrap a 64-bit count to zero.
        if (voxels > MaxImageBytes / std::uint64_t(s.dims[i]))
            throw InputError(file, "dim", "the header's dimensions need more than the limit of " +
                                              std::to_string(MaxImageBytes >> 20) + " MiB");
        voxels *= std::uint64_t(s.dims[i]);
    }
    for (int i = 6; i <= s.dims[0]; ++i)
        if (s.dims[i] > 1) throw InputError(file, "dim[" + std::to_string(i) + "]", "dimensions beyond time and vector are not supported");
    for (int i = 1; i <= std::min<std::int64_t>(3, s.dims[0]); ++i)
        if (!(std::isfinite(s.pixdim[i]) && s.pixdim[i] > 0.0))
            throw InputError(file, "pixdim[" + std::to_string(i) + "]", "spacing must be positive and finite");
    const int bits = bitsOf(s.datatype);
    if (bits == 0) throw InputError(file, "datatype", "unsupported NIfTI datatype code " + std::to_string(s.datatype));
    if (s.bitpix != bits)
        throw InputError(file, "bitpix", "is " + std::to_string(s.bitpix) + " but datatype " + std::to_string(s.datatype) + " has " + std::to_string(bits));
    if (s.voxOffset < std::uint64_t(headerBytes))
        throw InputError(file, "vox_offset", "must be at least " + std::to_string(headerBytes));
    s.dataBytes = voxels * std::uint64_t(bits / 8);
    if (voxels > (MaxImageBytes / 8) || s.dataBytes > MaxImageBytes)
        throw InputError(file, "dim", "the header's dimensions need " + std::to_string(s.dataBytes >> 20) +
                                          " MiB, more than the limit of " + std::to_string(MaxImageBytes >> 20) + " MiB");
    const std::uint64_t needed = s.voxOffset + s.dataBytes;
    if (!s.compressed) {
        if (fileSize < needed)
            throw InputError(file, "dim", "the header's dimensions need " + std::to_string(needed) +
                                              " bytes but the file holds " + std::to_string(fileSize));
        return;
    }
    // A compressed stream cannot expand beyond ~1032:1; anything beyond is a lie. The gzip
    // trailer's size (modulo 2^32) is only the last member's when the file has several members
    // (pigz, concatenated files), so it guides the reader (NiftiVoxels) but refuses nothing here.
    if (needed / 1032 > fileSize + 1024)
        throw InputError(file, "dim", "the header's dimensions cannot fit in a compressed file of this size");
}

}  // namespace

NiftiHeaderSummary checkNiftiHeader(const std::filesystem::path& file) {
    std::error_code ec;
    requireRegularFile(file);  // never opens a FIFO or a device (gzopen would wait on one)
    const std::uint64_t fileSize = std::filesystem::file_size(file, ec);

    unsigned char h[540] = {0};
    NiftiHeaderSummary s;
    const std::size_t got = readHeaderBytes(file, h, s.compressed);
    const std::int32_t sizeofHdr = field<std::int32_t>(h, 0, false);
    if (sizeofHdr == 348 || swapped(sizeofHdr) == 348) {
        s.swapped = sizeofHdr != 348;
        const char* magic = reinterpret_cast<const char*>(h + 344);
        if (std::memcmp(magic, "ni1\0", 4) == 0)
            throw InputError(file, "magic", "a separate .hdr/.img pair is not supported; convert to .nii");
        if (std::memcmp(magic, "n+1\0", 4) != 0) throw InputError(file, "magic", "expected \"n+1\" or \"ni1\"");
        readFields(h, Nifti1, s);
    } else if (sizeofHdr == 540 || swapped(sizeofHdr) == 540) {
        s.swapped = sizeofHdr != 540;
        s.version = 2;
        if (got < 540) throw InputError(file, "header", "file ends inside the 540-byte NIfTI-2 header");
        const char* magic = reinterpret_cast<const char*>(h + 4);
        if (std::memcmp(magic, "ni2\0", 4) == 0)
            throw InputError(file, "magic", "a separate .hdr/.img pair is not supported; convert to .nii");
        // The four bytes after "n+2\0" (\r\n\032\n) catch files mangled by text-mode transfers.
        if (std::memcmp(magic, "n+2\0\r\n\032\n", 8) != 0)
            throw InputError(file, "magic", "expected \"n+2\" followed by \\r\\n\\032\\n");
        readFields(h, Nifti2, s);
    } else {
        throw InputError(file, "sizeof_hdr", "expected 348 (NIfTI-1) or 540 (NIfTI-2)");
    }
    checkSizes(file, fileSize, s);
    return s;
}

}  // namespace phasecast::io
