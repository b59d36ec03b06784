#include "io/vtk/VtiReader.h"

#include "io/GridGeometry.h"
#include "io/meta/ImagePayload.h"
#include "io/InputError.h"
#include "io/vtk/VtkErrorGuard.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkXMLImageDataReader.h>

#include <cstring>

namespace phasecast::io {

using namespace fusion;

namespace {
StoredType storedTypeOf(int vtkType, const std::filesystem::path& file) {
    switch (vtkType) {
    case VTK_UNSIGNED_CHAR: return StoredType::UInt8;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR: return StoredType::Int8;
    case VTK_UNSIGNED_SHORT: return StoredType::UInt16;
    case VTK_SHORT: return StoredType::Int16;
    case VTK_UNSIGNED_INT: return StoredType::UInt32;
    case VTK_INT: return StoredType::Int32;
    case VTK_UNSIGNED_LONG_LONG: return StoredType::UInt64;
    case VTK_LONG_LONG: return StoredType::Int64;
    case VTK_FLOAT: return StoredType::Float32;
    case VTK_DOUBLE: return StoredType::Float64;
    default: throw InputError(file, "PointData", "unsupported scalar type");
    }
}
}  // namespace

VolumeSequence readVti(const std::filesystem::path& file, const Progress& progress) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file, "", "no such file");
    const std::uint64_t fileSize = std::filesystem::file_size(file, ec);

    vtkNew<vtkXMLImageDataReader> reader;
    VtkErrorGuard guard(reader);
    reader->SetFileName(file.string().c_str());
    if (!reader->CanReadFile(file.string().c_str())) throw InputError(file, "VTKFile", "not a VTK XML ImageData file");
    reader->UpdateInformation();
    if (guard.failed()) throw InputError(file, "VTKFile", guard.message());
    int whole[6];
    reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    std::vector<std::uint64_t> sizes;
    for (int c = 0; c < 3; ++c) {
        const long long n = (long long)whole[2 * c + 1] - whole[2 * c] + 1;
        if (n < 1) throw InputError(file, "WholeExtent", "empty or inverted extent");
        sizes.push_back(std::uint64_t(n));
    }
    const std::uint64_t voxels = checkedImageBytes(sizes, 4, file, "WholeExtent") / 4;
    if (voxels / 1032 > fileSize + 1024)
        throw InputError(file, "WholeExtent", "the extent cannot fit in a file of " + std::to_string(fileSize) + " bytes");

    if (progress) progress(0.0, "reading VTK image data");
    reader->Update();
    if (guard.failed()) throw InputError(file, "data", guard.message());
    vtkImageData* image = reader->GetOutput();
    vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
    if (!scalars && image && image->GetPointData()->GetNumberOfArrays() > 0) scalars = image->GetPointData()->GetArray(0);
    if (!scalars) throw InputError(file, "PointData", "no point scalars");
    const int comps = scalars->GetNumberOfComponents();
    const StoredType stored = storedTypeOf(scalars->GetDataType(), file);
    if (comps == 2 || comps > 4 || (comps > 1 && stored != StoredType::UInt8))
        throw InputError(file, "NumberOfComponents", "only 1 component, or 3/4 (RGB/RGBA) of UInt8, are supported");
    int extent[6];
    image->GetExtent(extent);
    const ivec3 dims(extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1);
    if (std::uint64_t(scalars->GetNumberOfTuples()) != std::uint64_t(dims.x) * std::uint64_t(dims.y) * std::uint64_t(dims.z))
        throw InputError(file, "PointData", "the array length does not match the extent");

    double spacing[3], origin[3];
    image->GetSpacing(spacing);
    image->GetOrigin(origin);
    const vtkMatrix3x3* d = image->GetDirectionMatrix();
    std::vector<dvec3> steps;
    for (int c = 0; c < 3; ++c) {
        if (!(spacing[c] > 0.0)) throw InputError(file, "Spacing", "spacing must be positive");
        steps.emplace_back(dvec3(d->GetElement(0, c), d->GetElement(1, c), d->GetElement(2, c)) * spacing[c]);
    }
    // VTK's origin is index (0,0,0); the first stored voxel is at the extent's start.
    dvec3 first(origin[0], origin[1], origin[2]);
    for (int c = 0; c < 3; ++c) first += steps[std::size_t(c)] * double(extent[2 * c]);

    VolumeSequence seq;
    seq.geometry = gridGeometry(dims, steps, first, file, "Direction");
    seq.scalarType = sceneTypeOf(stored);
    seq.components = comps;
    std::vector<std::byte> raw(std::size_t(scalars->GetNumberOfValues()) * storedTypeSize(stored));
    std::memcpy(raw.data(), scalars->GetVoidPointer(0), raw.size());
    seq.frames.push_back(std::make_shared<const std::vector<std::byte>>(toSceneSamples(std::move(raw), stored, false)));
    seq.setEvenPhases();
    validateRead(seq, file);
    if (progress) progress(1.0, "read");
    return seq;
}

}  // namespace phasecast::io
