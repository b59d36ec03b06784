#include "io/nifti/NiftiHeaderWriter.h"

#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>

namespace phasecast::io {

using namespace fusion;

namespace {

// Byte offsets of the fields written, in nifti1.h's nifti_1_header and nifti2.h's nifti_2_header.
// NIfTI-2 widens dims and vox_offset to int64, floats to double and the codes to int32.
struct Layout {
    bool wide;
    std::size_t magic, datatype, bitpix, dim, pixdim, voxOffset, sclSlope, sclInter, xyztUnits, descrip, qformCode,
        sformCode, quatern, srow;
};
constexpr Layout Nifti1Layout{false, 344, 70, 72, 40, 76, 108, 112, 116, 123, 148, 252, 254, 256, 280};
constexpr Layout Nifti2Layout{true, 4, 12, 14, 16, 104, 168, 176, 184, 500, 240, 344, 348, 352, 400};

class HeaderBytes {
public:
    explicit HeaderBytes(int version) : l_(version == 2 ? Nifti2Layout : Nifti1Layout), h_(niftiVoxOffset(version), '\0') {}
    const Layout& layout() const { return l_; }
    // A float field (float32 in NIfTI-1, double in NIfTI-2), element i of an array at `offset`.
    void real(std::size_t offset, double value, int i = 0) {
        if (l_.wide) put(offset + 8 * std::size_t(i), value);
        else put(offset + 4 * std::size_t(i), float(value));
    }
    void dim(int i, std::int64_t value) {
        if (l_.wide) put(l_.dim + 8 * std::size_t(i), value);
        else put(l_.dim + 2 * std::size_t(i), std::int16_t(value));
    }
    // qform_code, sform_code: int16 in NIfTI-1, int32 in NIfTI-2.
    void code(std::size_t offset, int value) {
        if (l_.wide) put(offset, std::int32_t(value));
        else put(offset, std::int16_t(value));
    }
    template <typename T> void put(std::size_t offset, T value) { std::memcpy(h_.data() + offset, &value, sizeof value); }
    void bytes(std::size_t offset, const char* text, std::size_t n) { std::memcpy(h_.data() + offset, text, n); }
    std::string take() { return std::move(h_); }

private:
    Layout l_;
    std::string h_;
};

struct Datatype {
    std::int16_t code, bitpix;
};

Datatype datatypeOf(const VolumeSequence& seq) {
    if (seq.components == 1) {
        switch (seq.scalarType) {
        case ScalarType::UInt8: return {2, 8};
        case ScalarType::Int8: return {256, 8};
        case ScalarType::UInt16: return {512, 16};
        case ScalarType::Int16: return {4, 16};
        case ScalarType::Float32: return {16, 32};
        }
    }
    if (seq.scalarType == ScalarType::UInt8 && seq.components == 3) return {128, 24};   // RGB24
    if (seq.scalarType == ScalarType::UInt8 && seq.components == 4) return {2304, 32};  // RGBA32
    throw std::invalid_argument("NIfTI takes one component per voxel, or 8-bit RGB/RGBA; this sequence has " +
                                std::to_string(seq.components));
}

// nifti1.h's qform: a proper rotation as the quaternion (b, c, d) with a >= 0, and qfac = -1
// when the axes are left-handed (then the k column is negated before the rotation is taken).
void putQform(HeaderBytes& h, const dmat4& rasFromIndex, const dvec3& spacing) {
    dmat3 rotation;
    for (int c = 0; c < 3; ++c) rotation[c] = dvec3(rasFromIndex[c]) / spacing[c];
    const double qfac = glm::determinant(rotation) < 0.0 ? -1.0 : 1.0;
    rotation[2] *= qfac;
    glm::dquat q = glm::quat_cast(rotation);
    if (q.w < 0.0) q = -q;
    const std::size_t at = h.layout().quatern;
    h.real(h.layout().pixdim, qfac, 0);
    h.real(at, q.x, 0);
    h.real(at, q.y, 1);
    h.real(at, q.z, 2);
    for (int r = 0; r < 3; ++r) h.real(at, rasFromIndex[3][r], 3 + r);  // qoffset_x/y/z
}

}  // namespace

std::string niftiHeader(const VolumeSequence& seq, int version) {
    const Datatype type = datatypeOf(seq);
    const ivec3 d = seq.geometry.dims;
    const std::int64_t dims[8] = {4, d.x, d.y, d.z, std::int64_t(seq.frameCount()), 1, 1, 1};
    if (version != 2)
        for (const std::int64_t n : dims)
            if (n > std::numeric_limits<std::int16_t>::max())
                throw std::invalid_argument("NIfTI-1 holds at most 32767 voxels along an axis (and as many frames)");

    HeaderBytes h(version);
    const Layout& l = h.layout();
    h.put(0, std::int32_t(niftiHeaderBytes(version)));  // sizeof_hdr
    if (version == 2) h.bytes(l.magic, "n+2\0\r\n\032\n", 8);
    else h.bytes(l.magic, "n+1\0", 4);
    h.put(l.datatype, type.code);
    h.put(l.bitpix, type.bitpix);
    for (int i = 0; i < 8; ++i) h.dim(i, dims[i]);

    const dvec3 s = seq.geometry.spacing;
    const bool timed = seq.frameTimeMs > 0.0;
    const double pixdim[8] = {1.0, s.x, s.y, s.z, timed ? seq.frameTimeMs / 1000.0 : 1.0, 1.0, 1.0, 1.0};
    for (int i = 0; i < 8; ++i) h.real(l.pixdim, pixdim[i], i);
    const int units = NiftiUnitsMm | (timed ? NiftiUnitsSec : 0);
    if (l.wide) h.put(l.xyztUnits, std::int32_t(units));
    else h.put(l.xyztUnits, std::uint8_t(units));
    if (l.wide) h.put(l.voxOffset, std::int64_t(niftiVoxOffset(version)));
    else h.real(l.voxOffset, double(niftiVoxOffset(version)));
    h.real(l.sclSlope, seq.rescaleSlope);
    h.real(l.sclInter, seq.rescaleIntercept);
    h.bytes(l.descrip, "phasecast", 9);

    // LPS world -> NIfTI RAS.
    const dmat4 rasFromIndex = glm::scale(dmat4(1.0), dvec3(-1.0, -1.0, 1.0)) * seq.geometry.worldFromIndex();
    h.code(l.qformCode, 1);       // NIFTI_XFORM_SCANNER_ANAT
    h.code(l.sformCode, 2);       // NIFTI_XFORM_ALIGNED_ANAT
    putQform(h, rasFromIndex, s);  // sets pixdim[0] = qfac
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) h.real(l.srow, rasFromIndex[c][r], 4 * r + c);
    return h.take();
}

}  // namespace phasecast::io
