#include "io/NiftiWriter.h"

#include "io/AtomicFile.h"
#include "io/InputError.h"
#include "io/VtkErrorGuard.h"

#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <cstring>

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
}  // namespace

void writeNifti(const VolumeSequence& seq, const std::filesystem::path& file, const Progress& progress) {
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

    writeAtomically(file, Overwrite::Yes, [&](const std::filesystem::path& tmp) {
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
        if (guard.failed()) throw InputError(file, "", "writing failed: " + guard.message());
    });
    if (progress) progress(1.0, "written");
}

}  // namespace phasecast::io
