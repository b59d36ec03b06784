#include "io/nifti/NiftiWriter.h"

#include "io/output/OutputFile.h"
#include "io/InputError.h"
#include "io/vtk/VtkErrorGuard.h"

#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <memory>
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
// stream was written to its end.
void verifyNiftiLength(const std::filesystem::path& written, std::uint64_t dataBytes, const std::filesystem::path& target) {
    std::unique_ptr<std::remove_pointer_t<gzFile>, int (*)(gzFile)> gz(gzopen(written.c_str(), "rb"), &gzclose);
    unsigned char header[348];
    if (!gz || gzread(gz.get(), header, sizeof header) != int(sizeof header))
        throw OutputError(target, "the written NIfTI file is cut short (no complete header)");
    float voxOffset = 0.0f;
    std::memcpy(&voxOffset, header + 108, sizeof voxOffset);
    const std::uint64_t expected = std::uint64_t(voxOffset) + dataBytes;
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

}  // namespace

void writeNifti(const VolumeSequence& seq, const std::filesystem::path& file, const Progress& progress, Overwrite overwrite) {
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
        writer->SetTimeDimension(frames);
        writer->SetTimeSpacing(seq.frameTimeMs > 0 ? seq.frameTimeMs / 1000.0 : 1.0);
        writer->SetRescaleSlope(seq.rescaleSlope);
        writer->SetRescaleIntercept(seq.rescaleIntercept);
        writer->SetQFormMatrix(m);
        writer->SetSFormMatrix(m);
        writer->Write();
        if (guard.failed()) throw OutputError(file, "writing failed: " + guard.message());
    }, [&](const std::filesystem::path& tmp) { verifyNiftiLength(tmp, dataBytes, file); });
    if (progress) progress(1.0, "written");
}

}  // namespace phasecast::io
