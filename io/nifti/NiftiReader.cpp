#include "io/nifti/NiftiReader.h"

#include "io/InputError.h"
#include "io/nifti/NiftiHeaderCheck.h"
#include "io/nifti/NiftiVoxels.h"

#include <algorithm>
#include <cmath>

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
    default: return ScalarType::Float32;  // int32, uint32, int64, uint64, float32, float64
    }
}

// The qform of nifti1.h ("method 2"): a rotation from the quaternion (b, c, d), the voxel sizes
// and qfac = pixdim[0] scaling the k axis, then qoffset. Voxel (i, j, k) stays voxel (i, j, k):
// for qfac = -1 the reflection is a column of the matrix (det < 0), as nibabel and ITK keep it,
// not a reversal of the slices (VTK's convention).
dmat4 rasFromIndexByQform(const NiftiHeaderSummary& h) {
    double b = h.quatern[0], c = h.quatern[1], d = h.quatern[2];
    double a = 1.0 - (b * b + c * c + d * d);
    if (a < 1e-7) {  // nifti1_io's rule: a nearly unit (b, c, d) is a 180-degree rotation
        const double n = std::sqrt(b * b + c * c + d * d);
        if (n > 0.0) b /= n, c /= n, d /= n;
        a = 0.0;
    } else {
        a = std::sqrt(a);
    }
    const dmat3 r(dvec3(a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)),   // column 0
                  dvec3(2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)),   // column 1
                  dvec3(2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b));  // column 2
    const double qfac = h.pixdim[0] < 0.0 ? -1.0 : 1.0;
    dmat4 m(1.0);
    m[0] = dvec4(r[0] * h.pixdim[1], 0.0);
    m[1] = dvec4(r[1] * h.pixdim[2], 0.0);
    m[2] = dvec4(r[2] * (qfac * h.pixdim[3]), 0.0);
    m[3] = dvec4(h.qoffset[0], h.qoffset[1], h.qoffset[2], 1.0);
    return m;
}

dmat4 rasFromIndexBySform(const NiftiHeaderSummary& h) {
    dmat4 m(1.0);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) m[c][r] = h.srow[r][c];
    return m;
}

// The sform when its code is set, else the qform, else nifti1.h's "method 1" (spacing only, at
// the origin; ANALYZE files). nibabel's get_best_affine takes the same order for coded forms.
dmat4 rasFromIndex(const NiftiHeaderSummary& h, std::string& field, std::string& how) {
    if (h.sformCode > 0) {
        field = "srow_x";
        how = "sform";
        return rasFromIndexBySform(h);
    }
    if (h.qformCode > 0) {
        field = "quatern_b";
        how = h.pixdim[0] < 0.0 ? "qform (qfac -1)" : "qform";
        return rasFromIndexByQform(h);
    }
    field = "pixdim";
    how = "no qform or sform: spacing only";
    dmat4 m(1.0);
    for (int c = 0; c < 3; ++c) m[c][c] = h.dims[0] > c ? h.pixdim[c + 1] : 1.0;
    return m;
}

VolumeGeometry niftiGeometry(const NiftiHeaderSummary& h, const ivec3& dims, const std::filesystem::path& file, std::string& how) {
    std::string field;
    const dmat4 lpsFromRas = glm::scale(dmat4(1.0), dvec3(-1.0, -1.0, 1.0));
    const dmat4 worldFromIndex = lpsFromRas * rasFromIndex(h, field, how);
    VolumeGeometry g;
    g.dims = dims;
    for (int c = 0; c < 3; ++c) {
        dvec3 axis(worldFromIndex[c]);
        // A 2D image may leave its third axis zero (pixdim[3] or srow column 0): the normal of
        // its plane, 1 mm, right-handed, as the other readers place a 2D image.
        if (c == 2 && h.dims[0] < 3 && !(glm::length(axis) > 0.0)) axis = glm::cross(g.direction[0], g.direction[1]);
        const double len = glm::length(axis);
        if (!(std::isfinite(len) && len > 0.0)) throw InputError(file, field, "the voxel axes are degenerate");
        g.spacing[c] = len;
        g.direction[c] = axis / len;
    }
    g.origin = dvec3(worldFromIndex[3]);
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(g.origin[c])) throw InputError(file, field, "the origin is not finite");
    if (std::abs(glm::determinant(g.direction)) < 1e-3) throw InputError(file, field, "the voxel axes are degenerate");
    return g;
}

}  // namespace

namespace {

// Everything but the voxels, and how to read them.
struct NiftiHeaderRead {
    VolumeSequence sequence;  // frames sized, entries empty
    NiftiVoxels voxels;
};

NiftiHeaderRead readNiftiHeader(const std::filesystem::path& file, const Progress& progress) {
    const NiftiHeaderSummary header = checkNiftiHeader(file);
    if (header.dims[0] > 4 && header.dims[5] > 1)
        throw InputError(file, "dim[5]", "vector-valued NIfTI (dim[5] > 1) is not a volume sequence");
    if (progress) progress(0.0, "reading the NIfTI header");

    const ivec3 dims(int(header.dims[1]), header.dims[0] >= 2 ? int(header.dims[2]) : 1, header.dims[0] >= 3 ? int(header.dims[3]) : 1);
    const int frames = std::max(1, header.dims[0] >= 4 ? int(header.dims[4]) : 1);
    const bool rgb = header.datatype == 128 || header.datatype == 2304;
    const int perFrame = rgb ? (header.datatype == 128 ? 3 : 4) : 1;

    VolumeSequence seq;
    seq.scalarType = scalarTypeOfNifti(header.datatype);
    seq.components = perFrame;
    // nifti1.h: scl_slope 0 means no scaling; nibabel reads NaN the same way.
    const bool scaled = header.sclSlope != 0.0 && !std::isnan(header.sclSlope);
    seq.rescaleSlope = scaled ? header.sclSlope : 1.0;
    seq.rescaleIntercept = scaled && !std::isnan(header.sclInter) ? header.sclInter : 0.0;
    if (!std::isfinite(seq.rescaleSlope) || !std::isfinite(seq.rescaleIntercept))
        throw InputError(file, "scl_slope", "rescale slope and intercept must be finite");

    std::string how;
    seq.geometry = niftiGeometry(header, dims, file, how);
    seq.readReport.path = "NIfTI-" + std::to_string(header.version) + (header.compressed ? " (gzip)" : "") + ", " + how;

    // Frame time: pixdim[4] in the file's time unit (xyzt_units bits 3-5).
    const int timeUnit = header.xyztUnits & 0x38;
    const double unitMs = timeUnit == 8 ? 1000.0 : timeUnit == 16 ? 1.0 : timeUnit == 24 ? 1e-3 : 0.0;
    if (frames > 1 && unitMs > 0.0 && header.pixdim[4] > 0.0 && std::isfinite(header.pixdim[4]))
        seq.frameTimeMs = header.pixdim[4] * unitMs;

    seq.frames.resize(std::size_t(frames));
    seq.setEvenPhases();
    if (seq.frameTimeMs > 0.0) {
        // Even phases over the frames' own length: one cycle assumed (NIfTI states no heart rate).
        seq.phaseSource = PhaseSource::FileTiming;
        seq.cycleMs = double(frames) * seq.frameTimeMs;
        seq.cycleAssumed = true;
    }
    return {std::move(seq), NiftiVoxels{header, dims, frames, perFrame}};
}

}  // namespace

VolumeSequence readNifti(const std::filesystem::path& file, const Progress& progress) {
    NiftiHeaderRead read = readNiftiHeader(file, progress);
    VolumeSequence& seq = read.sequence;
    seq.frames = readNiftiFrames(file, read.voxels, progress, &seq.readReport.notes);
    validateRead(seq, file);
    return seq;
}

void readNiftiFrameByFrame(const std::filesystem::path& file, const NiftiFrameByFrame& to, const Progress& progress) {
    NiftiHeaderRead read = readNiftiHeader(file, progress);
    if (to.prepare) to.prepare(read.sequence);
    try {
        read.sequence.validateHeader();
    } catch (const std::invalid_argument& e) {
        throw InputError(file, "geometry", e.what());
    }
    if (to.onHeader) to.onHeader(read.sequence);
    readNiftiFrames(file, read.voxels, [&](std::size_t k, FrameData d) { to.onFrame(k, std::move(d)); }, progress,
                    &read.sequence.readReport.notes, to.buffers);
}

}  // namespace phasecast::io
