#include "io/nifti/NiftiWriter.h"

#include "io/nifti/Nifti2Header.h"
#include "io/TextFields.h"

#include "io/output/OutputFile.h"
#include "io/InputError.h"
#include "io/vtk/VtkErrorGuard.h"

#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>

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
int vtkTypeOf(ScalarType t) {
    switch (t) {
    case ScalarType::UInt8: return VTK_UNSIGNED_CHAR;
    case ScalarType::Int8: return VTK_SIGNED_CHAR;
    case ScalarType::UInt16: return VTK_UNSIGNED_SHORT;
    case ScalarType::Int16: return VTK_SHORT;
    case ScalarType::Float32: return VTK_FLOAT;
    }
    return VTK_UNSIGNED_CHAR;
}
// VTK's writer does not report every failed write (a full disk, a file size limit): the file it
// left is checked instead. Its length must be the header's vox_offset plus the voxel bytes; for
// .nii.gz, the gzip trailer's ISIZE holds that length modulo 2^32 and is present only when the
// stream was written to its end. vox_offset is a float at byte 108 of a NIfTI-1 header, an
// int64 at byte 168 of a NIfTI-2 one (nifti1.h, nifti2.h).
void verifyNiftiLength(const std::filesystem::path& written, std::uint64_t dataBytes, int version, const std::filesystem::path& target) {
    std::unique_ptr<std::remove_pointer_t<gzFile>, int (*)(gzFile)> gz(gzopen(written.c_str(), "rb"), &gzclose);
    const int headerBytes = version == 2 ? 540 : 348;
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

// NIfTI-1's dim[] are int16. VTK 9.1 also carries frames x components in one short (its time
// and vector dims start as the image's component count), so their product is bounded too.
bool exceedsNifti1(const VolumeSequence& seq) {
    const ivec3 d = seq.geometry.dims;
    const std::int64_t frameComponents = std::int64_t(seq.frameCount()) * seq.components;
    return std::max({d.x, d.y, d.z}) > MaxNifti1Dimension || frameComponents > MaxNifti1Dimension;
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

// NIfTI-1 through VTK: the frames interleaved as VTK's components, sform and qform from the
// RAS matrix of VTK's data coordinates (spacing * index).
void writeNifti1WithVtk(const VolumeSequence& seq, const std::filesystem::path& file, const Progress& progress,
                        Overwrite overwrite) {
    const ivec3 d = seq.geometry.dims;
    const int frames = int(seq.frameCount());
    const int comps = frames * seq.components;
    vtkNew<vtkImageData> image;
    image->SetDimensions(d.x, d.y, d.z);
    image->SetSpacing(seq.geometry.spacing.x, seq.geometry.spacing.y, seq.geometry.spacing.z);
    image->SetOrigin(0, 0, 0);
    image->AllocateScalars(vtkTypeOf(seq.scalarType), comps);
    auto* dst = static_cast<std::byte*>(image->GetScalarPointer());
    const std::size_t voxels = seq.geometry.voxelCount();
    const std::size_t bps = bytesPerScalar(seq.scalarType) * seq.components;
    for (int f = 0; f < frames; ++f) {
        const std::byte* src = seq.frames[f]->data();
        for (std::size_t v = 0; v < voxels; ++v)
            std::memcpy(dst + (v * frames + f) * bps, src + v * bps, bps);
        if (progress) progress(0.5 * (f + 1) / frames, "interleaving frames");
    }

    // LPS world -> NIfTI RAS; VTK wants the matrix from its data coordinates (spacing * index).
    const dmat4 rasFromLps = glm::scale(dmat4(1.0), dvec3(-1.0, -1.0, 1.0));
    dmat4 worldFromData(seq.geometry.direction);
    worldFromData[3] = dvec4(seq.geometry.origin, 1.0);
    const dmat4 rasFromData = rasFromLps * worldFromData;
    vtkNew<vtkMatrix4x4> m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m->SetElement(r, c, rasFromData[c][r]);

    const std::uint64_t dataBytes = std::uint64_t(voxels) * bps * std::uint64_t(frames);
    writeOutputWithLibrary(file, overwrite, [&](const std::filesystem::path& tmp) {
        vtkNew<vtkNIFTIImageWriter> writer;
        VtkErrorGuard guard(writer);
        writer->SetInputData(image);
        writer->SetFileName(tmp.string().c_str());
        writer->SetNIFTIVersion(1);
        writer->SetTimeDimension(frames);
        writer->SetTimeSpacing(seq.frameTimeMs > 0 ? seq.frameTimeMs / 1000.0 : 1.0);
        writer->SetRescaleSlope(seq.rescaleSlope);
        writer->SetRescaleIntercept(seq.rescaleIntercept);
        writer->SetQFormMatrix(m);
        writer->SetSFormMatrix(m);
        writer->Write();
        if (guard.failed()) throw OutputError(file, "writing failed: " + guard.message());
    }, [&](const std::filesystem::path& tmp) { verifyNiftiLength(tmp, dataBytes, 1, file); });
}

// NIfTI-2: our header (Nifti2Header.h, where it says why not VTK's), then the frames as stored,
// one after another; through zlib for .nii.gz and zlib's transparent mode ("T") for .nii, so
// that both go through one checked path.
void writeNifti2(const VolumeSequence& seq, const std::filesystem::path& file, const Progress& progress, Overwrite overwrite) {
    std::string header;
    try {
        header = nifti2Header(seq);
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
    }, [&](const std::filesystem::path& tmp) { verifyNiftiLength(tmp, dataBytes, 2, file); });
}

}  // namespace

void writeNifti(const VolumeSequence& seq, const std::filesystem::path& file, const Progress& progress, Overwrite overwrite,
                NiftiVersion requested) {
    const int version = niftiVersionFor(seq, requested);
    // Refused before a voxel is copied: NIfTI-1's int16 dims would wrap.
    if (version == 1 && exceedsNifti1(seq))
        throw OutputError(file, "NIfTI-1 holds at most " + std::to_string(MaxNifti1Dimension) +
                                    " voxels along an axis (and as many frames); write NIfTI-2 for this grid");
    if (version == 2) writeNifti2(seq, file, progress, overwrite);
    else writeNifti1WithVtk(seq, file, progress, overwrite);
    if (progress) progress(1.0, "written");
}

}  // namespace phasecast::io
