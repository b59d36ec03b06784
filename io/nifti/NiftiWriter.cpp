#include "io/nifti/NiftiWriter.h"

#include "io/nifti/NiftiHeaderWriter.h"
#include "io/TextFields.h"

#include "io/output/OutputFile.h"
#include "io/InputError.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace phasecast::io {

using namespace fusion;

namespace {

// After the writes zlib reported as done, the file left is measured as well (a full disk or a
// file size limit must not leave a short file that is renamed into place). Its length must be the header's vox_offset plus the voxel bytes; for
// .nii.gz, the gzip trailer's ISIZE holds that length modulo 2^32 and is present only when the
// stream was written to its end. vox_offset is a float at byte 108 of a NIfTI-1 header, an
// int64 at byte 168 of a NIfTI-2 one (nifti1.h, nifti2.h).
void verifyNiftiLength(const std::filesystem::path& written, std::uint64_t dataBytes, int version, const std::filesystem::path& target) {
    std::unique_ptr<std::remove_pointer_t<gzFile>, int (*)(gzFile)> gz(gzopen(written.c_str(), "rb"), &gzclose);
    const int headerBytes = int(niftiHeaderBytes(version));
    unsigned char header[540];
    if (!gz || gzread(gz.get(), header, unsigned(headerBytes)) != headerBytes)
        throw OutputError(target, "the written NIfTI file is cut short (no complete header)");
    std::int32_t sizeofHdr = 0;
    std::memcpy(&sizeofHdr, header, sizeof sizeofHdr);
    if (sizeofHdr != headerBytes)
        throw OutputError(target, "the written NIfTI file has sizeof_hdr " + std::to_string(sizeofHdr) + ", expected " +
                                      std::to_string(headerBytes) + " (NIfTI-" + std::to_string(version) + ")");
    std::uint64_t voxOffset = 0;
    if (version == 2) {
        std::int64_t offset = 0;
        std::memcpy(&offset, header + 168, sizeof offset);
        voxOffset = std::uint64_t(std::max<std::int64_t>(offset, 0));
    } else {
        float offset = 0.0f;
        std::memcpy(&offset, header + 108, sizeof offset);
        voxOffset = std::uint64_t(offset);
    }
    const std::uint64_t expected = voxOffset + dataBytes;
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(written, ec);
    if (ec) throw OutputError(target, "the written NIfTI file cannot be measured: " + ec.message());
    if (gzdirect(gz.get())) {
        if (size != expected)
            throw OutputError(target, "the written NIfTI file has " + std::to_string(size) + " bytes, expected " + std::to_string(expected));
        return;
    }
    std::ifstream in(written, std::ios::binary);
    unsigned char isize[4] = {};
    in.seekg(-4, std::ios::end);
    in.read(reinterpret_cast<char*>(isize), 4);
    const std::uint32_t stored = std::uint32_t(isize[0]) | std::uint32_t(isize[1]) << 8 | std::uint32_t(isize[2]) << 16 |
                                 std::uint32_t(isize[3]) << 24;
    if (!in || stored != std::uint32_t(expected & 0xffffffffu))
        throw OutputError(target, "the written NIfTI file is incomplete (its gzip stream does not end with the expected length)");
}

// NIfTI-1's dim[] are int16: the axes and the frame count (dim[4]; RGB/RGBA components are in
// the datatype, not a dim).
bool exceedsNifti1(const VolumeSequence& seq) {
    const ivec3 d = seq.geometry.dims;
    return std::max({d.x, d.y, d.z}) > MaxNifti1Dimension || seq.frameCount() > std::size_t(MaxNifti1Dimension);
}

}  // namespace

int niftiVersionFor(const VolumeSequence& seq, NiftiVersion requested) {
    switch (requested) {
    case NiftiVersion::Nifti1: return 1;
    case NiftiVersion::Nifti2: return 2;
    case NiftiVersion::Auto: break;
    }
    return exceedsNifti1(seq) ? 2 : 1;
}

namespace {

// Either version: our header (NiftiHeaderWriter.h, where it says why not VTK's), then the frames
// as stored, one after another; through zlib for .nii.gz and zlib's transparent mode ("T") for
// .nii, so that both go through one checked path.
void writeNiftiFile(const VolumeSequence& seq, const std::filesystem::path& file, const Progress& progress, Overwrite overwrite,
                    int version) {
    std::string header;
    try {
        header = niftiHeader(seq, version);
    } catch (const std::invalid_argument& e) {
        throw OutputError(file, e.what());
    }
    const bool compressed = lowercase(file.extension().string()) == ".gz";
    const std::size_t frameBytes = seq.geometry.voxelCount() * bytesPerScalar(seq.scalarType) * std::size_t(seq.components);
    const std::uint64_t dataBytes = std::uint64_t(frameBytes) * seq.frameCount();
    writeOutputWithLibrary(file, overwrite, [&](const std::filesystem::path& tmp) {
        std::unique_ptr<std::remove_pointer_t<gzFile>, int (*)(gzFile)> gz(gzopen(tmp.c_str(), compressed ? "wb" : "wbT"), &gzclose);
        if (!gz) throw OutputError(file, "cannot open the temporary file for writing");
        const auto write = [&](const void* bytes, std::size_t size) {
            // gzwrite takes an unsigned count: 256 MiB at a time.
            for (std::size_t done = 0; done < size;) {
                const unsigned chunk = unsigned(std::min<std::size_t>(size - done, std::size_t(256) << 20));
                if (gzwrite(gz.get(), static_cast<const char*>(bytes) + done, chunk) != int(chunk)) {
                    int err = 0;
                    const char* why = gzerror(gz.get(), &err);
                    throw OutputError(file, std::string("writing failed: ") + (why ? why : "zlib error"));
                }
                done += chunk;
            }
        };
        write(header.data(), header.size());
        for (std::size_t f = 0; f < seq.frameCount(); ++f) {
            write(seq.frames[f]->data(), frameBytes);
            if (progress) progress(double(f + 1) / double(seq.frameCount()), "writing frames");
        }
        if (gzclose(gz.release()) != Z_OK) throw OutputError(file, "writing failed: the compressed stream could not be finished");
    }, [&](const std::filesystem::path& tmp) { verifyNiftiLength(tmp, dataBytes, version, file); });
}

}  // namespace

void writeNifti(const VolumeSequence& seq, const std::filesystem::path& file, const Progress& progress, Overwrite overwrite,
                NiftiVersion requested) {
    const int version = niftiVersionFor(seq, requested);
    // Refused before a voxel is copied: NIfTI-1's int16 dims would wrap.
    if (version == 1 && exceedsNifti1(seq))
        throw OutputError(file, "NIfTI-1 holds at most " + std::to_string(MaxNifti1Dimension) +
                                    " voxels along an axis (and as many frames); write NIfTI-2 for this grid");
    writeNiftiFile(seq, file, progress, overwrite, version);
    if (progress) progress(1.0, "written");
}

}  // namespace phasecast::io
