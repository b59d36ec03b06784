#include "io/NiftiReader.h"

#include "io/InputError.h"
#include "io/NiftiHeaderCheck.h"
#include "io/NiftiVoxels.h"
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

// The sample type phasecast keeps: 8/16-bit as stored, wider types as float32.
ScalarType scalarTypeOfNifti(int datatype) {
    switch (datatype) {
    case 2:
    case 128:
    case 2304: return ScalarType::UInt8;
    case 256: return ScalarType::Int8;
    case 4: return ScalarType::Int16;
    case 512: return ScalarType::UInt16;
    default: return ScalarType::Float32;  // int32, uint32, float32, float64
    }
}

}  // namespace

VolumeSequence readNifti(const std::filesystem::path& file, const Progress& progress) {
    const NiftiHeaderSummary header = checkNiftiHeader(file);
    if (header.dims[0] > 4 && header.dims[5] > 1)
        throw InputError(file, "dim[5]", "vector-valued NIfTI (dim[5] > 1) is not a volume sequence");
    if (progress) progress(0.0, "reading the NIfTI header");

    // VTK reads the header and owns the conventions (sform/qform, qfac); the voxels are read
    // below in one pass, frame by frame as the file stores them.
    vtkNew<vtkNIFTIImageReader> reader;
    VtkErrorGuard guard(reader);
    reader->SetFileName(file.string().c_str());
    reader->TimeAsVectorOn();
    reader->UpdateInformation();
    if (guard.failed()) throw InputError(file, "header", guard.message());

    const ivec3 dims(header.dims[1], header.dims[0] >= 2 ? header.dims[2] : 1, header.dims[0] >= 3 ? header.dims[3] : 1);
    const int frames = std::max(1, header.dims[0] >= 4 ? header.dims[4] : 1);
    const bool rgb = header.datatype == 128 || header.datatype == 2304;
    const int perFrame = rgb ? (header.datatype == 128 ? 3 : 4) : 1;

    VolumeSequence seq;
    seq.scalarType = scalarTypeOfNifti(header.datatype);
    seq.components = perFrame;
    seq.rescaleSlope = reader->GetRescaleSlope() == 0.0 ? 1.0 : reader->GetRescaleSlope();
    seq.rescaleIntercept = reader->GetRescaleSlope() == 0.0 ? 0.0 : reader->GetRescaleIntercept();
    if (!std::isfinite(seq.rescaleSlope) || !std::isfinite(seq.rescaleIntercept))
        throw InputError(file, "scl_slope", "rescale slope and intercept must be finite");

    // Geometry: VTK data coordinates (origin + spacing * index) -> RAS through the sform
    // (spacing factored out, slice order flipped for qfac = -1), then RAS -> LPS.
    double spacing[3], origin[3];
    reader->GetDataSpacing(spacing);
    reader->GetDataOrigin(origin);
    vtkMatrix4x4* m = reader->GetNIFTIHeader()->GetSFormCode() > 0 ? reader->GetSFormMatrix() : nullptr;
    if (!m && reader->GetNIFTIHeader()->GetQFormCode() > 0) m = reader->GetQFormMatrix();
    dmat4 rasFromData(1.0);
    if (m)
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) rasFromData[c][r] = m->GetElement(r, c);
    dmat4 dataFromIndex(1.0);
    for (int c = 0; c < 3; ++c) {
        dataFromIndex[c][c] = spacing[c];
        dataFromIndex[3][c] = origin[c];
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

    NiftiVoxels voxels{header, dims, frames, perFrame, reader->GetQFac() < 0.0};
    seq.frames = readNiftiFrames(file, voxels, progress);
    seq.setEvenPhases();
    if (seq.frameTimeMs > 0.0) seq.phaseSource = PhaseSource::FileTiming;
    validateRead(seq, file);
    return seq;
}

}  // namespace phasecast::io
