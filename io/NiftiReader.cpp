#include "io/NiftiReader.h"

#include "io/InputError.h"
#include "io/NiftiHeaderCheck.h"
#include "io/VtkErrorGuard.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>

namespace phasecast::io {

using namespace fusion;

namespace {

ScalarType scalarTypeOf(int vtkType, const std::filesystem::path& file) {
    switch (vtkType) {
    case VTK_UNSIGNED_CHAR: return ScalarType::UInt8;
    case VTK_SIGNED_CHAR:
    case VTK_CHAR: return ScalarType::Int8;
    case VTK_SHORT: return ScalarType::Int16;
    case VTK_UNSIGNED_SHORT: return ScalarType::UInt16;
    case VTK_FLOAT:
    case VTK_DOUBLE:
    case VTK_INT:
    case VTK_UNSIGNED_INT: return ScalarType::Float32;  // converted below
    default: throw InputError(file, "datatype", "unsupported scalar type");
    }
}

}  // namespace

VolumeSequence readNifti(const std::filesystem::path& file, const Progress& progress) {
    const NiftiHeaderSummary header = checkNiftiHeader(file);
    if (header.dims[0] > 4 && header.dims[5] > 1)
        throw InputError(file, "dim[5]", "vector-valued NIfTI (dim[5] > 1) is not a volume sequence");
    if (progress) progress(0.0, "reading NIfTI");

    vtkNew<vtkNIFTIImageReader> reader;
    VtkErrorGuard guard(reader);
    reader->SetFileName(file.string().c_str());
    reader->TimeAsVectorOn();
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    if (guard.failed()) throw InputError(file, "data", guard.message());
    vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
    if (!scalars) throw InputError(file, "data", "no voxel data could be read");

    int extent[6];
    image->GetExtent(extent);
    const ivec3 dims(extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1);
    const int frames = std::max(1, header.dims[0] >= 4 ? header.dims[4] : 1);
    const int components = scalars->GetNumberOfComponents();
    const bool rgb = header.datatype == 128 || header.datatype == 2304;
    const int perFrame = rgb ? (header.datatype == 128 ? 3 : 4) : 1;
    if (components != frames * perFrame)
        throw InputError(file, "dim[4]", "expected " + std::to_string(frames) + " frames, the reader produced " +
                                             std::to_string(components / perFrame));

    VolumeSequence seq;
    seq.scalarType = scalarTypeOf(scalars->GetDataType(), file);
    seq.components = perFrame;
    seq.rescaleSlope = reader->GetRescaleSlope() == 0.0 ? 1.0 : reader->GetRescaleSlope();
    seq.rescaleIntercept = reader->GetRescaleSlope() == 0.0 ? 0.0 : reader->GetRescaleIntercept();
    if (!std::isfinite(seq.rescaleSlope) || !std::isfinite(seq.rescaleIntercept))
        throw InputError(file, "scl_slope", "rescale slope and intercept must be finite");

    // Geometry: VTK data coordinates (origin + spacing * index) -> RAS through the sform
    // (spacing factored out, slice order already flipped for qfac = -1), then RAS -> LPS.
    double spacing[3], origin[3];
    image->GetSpacing(spacing);
    image->GetOrigin(origin);
    vtkMatrix4x4* m = reader->GetNIFTIHeader()->GetSFormCode() > 0 ? reader->GetSFormMatrix() : nullptr;
    if (!m && reader->GetNIFTIHeader()->GetQFormCode() > 0) m = reader->GetQFormMatrix();
    dmat4 rasFromData(1.0);
    if (m)
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) rasFromData[c][r] = m->GetElement(r, c);
    dmat4 dataFromIndex(1.0);
    for (int c = 0; c < 3; ++c) {
        dataFromIndex[c][c] = spacing[c];
        dataFromIndex[3][c] = origin[c] + spacing[c] * extent[2 * c];
    }
    const dmat4 lpsFromRas = glm::scale(dmat4(1.0), dvec3(-1.0, -1.0, 1.0));
    const dmat4 worldFromIndex = lpsFromRas * rasFromData * dataFromIndex;
    seq.geometry.dims = dims;
    for (int c = 0; c < 3; ++c) {
        const dvec3 axis(worldFromIndex[c]);
        const double len = glm::length(axis);
        if (!(std::isfinite(len) && len > 0.0))
            throw InputError(file, m ? "srow/quatern" : "pixdim", "the voxel axes are degenerate");
        seq.geometry.spacing[c] = len;
        seq.geometry.direction[c] = axis / len;
    }
    seq.geometry.origin = dvec3(worldFromIndex[3]);
    if (std::abs(glm::determinant(seq.geometry.direction)) < 1e-3)
        throw InputError(file, "srow", "the sform axes are degenerate");

    // Frame time: pixdim[4] in the file's time unit (xyzt_units bits 3-5).
    const int timeUnit = header.xyztUnits & 0x38;
    const double unitMs = timeUnit == 8 ? 1000.0 : timeUnit == 16 ? 1.0 : timeUnit == 24 ? 1e-3 : 0.0;
    if (frames > 1 && unitMs > 0.0 && header.pixdim[4] > 0.0) seq.frameTimeMs = header.pixdim[4] * unitMs;

    // De-interleave the frames (VTK stores time as components) into one buffer per frame.
    const std::size_t voxels = std::size_t(dims.x) * dims.y * dims.z;
    const std::size_t bps = bytesPerScalar(seq.scalarType);
    const std::size_t frameBytes = voxels * perFrame * bps;
    const bool convert = scalars->GetDataType() == VTK_DOUBLE || scalars->GetDataType() == VTK_INT ||
                         scalars->GetDataType() == VTK_UNSIGNED_INT;
    const auto* src = static_cast<const std::byte*>(scalars->GetVoidPointer(0));
    const std::size_t srcBps = std::size_t(scalars->GetDataTypeSize());
    for (int f = 0; f < frames; ++f) {
        auto data = std::make_shared<std::vector<std::byte>>(frameBytes);
        std::byte* dst = data->data();
        const unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
        auto work = [&](unsigned t) {
            for (std::size_t v = t; v < voxels; v += threads) {
                for (int c = 0; c < perFrame; ++c) {
                    const std::size_t si = v * components + std::size_t(f) * perFrame + c;
                    std::byte* d = dst + (v * perFrame + c) * bps;
                    if (convert) {
                        const float value = float(scalars->GetComponent(vtkIdType(v), f * perFrame + c));
                        std::memcpy(d, &value, 4);
                    } else {
                        std::memcpy(d, src + si * srcBps, bps);
                    }
                }
            }
        };
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
        work(0);
        for (auto& th : pool) th.join();
        seq.frames.push_back(std::move(data));
        if (progress) progress(double(f + 1) / frames, "de-interleaving frames");
    }
    seq.setEvenPhases();
    if (seq.frameTimeMs > 0.0) seq.phaseSource = PhaseSource::FileTiming;
    try {
        seq.validate();
    } catch (const std::invalid_argument& e) {
        throw InputError(file, "geometry", e.what());
    }
    return seq;
}

}  // namespace phasecast::io
