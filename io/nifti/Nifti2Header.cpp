#include "io/nifti/Nifti2Header.h"

#include <glm/gtc/quaternion.hpp>

#include <cstring>
#include <stdexcept>

namespace phasecast::io {

using namespace fusion;

namespace {

// Byte offsets of nifti2.h's nifti_2_header.
namespace at {
constexpr std::size_t SizeofHdr = 0, Magic = 4, Datatype = 12, Bitpix = 14, Dim = 16, Pixdim = 104, VoxOffset = 168,
                      SclSlope = 176, SclInter = 184, Descrip = 240, QformCode = 344, SformCode = 348, Quatern = 352,
                      Srow = 400;
}

template <typename T> void put(std::string& h, std::size_t offset, T value) { std::memcpy(h.data() + offset, &value, sizeof value); }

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
void putQform(std::string& h, const dmat4& rasFromIndex, const dvec3& spacing) {
    dmat3 rotation;
    for (int c = 0; c < 3; ++c) rotation[c] = dvec3(rasFromIndex[c]) / spacing[c];
    const double qfac = glm::determinant(rotation) < 0.0 ? -1.0 : 1.0;
    rotation[2] *= qfac;
    glm::dquat q = glm::quat_cast(rotation);
    if (q.w < 0.0) q = -q;
    put(h, at::Pixdim, qfac);
    put(h, at::Quatern + 0, q.x);
    put(h, at::Quatern + 8, q.y);
    put(h, at::Quatern + 16, q.z);
    for (int r = 0; r < 3; ++r) put(h, at::Quatern + 24 + 8 * r, rasFromIndex[3][r]);  // qoffset_x/y/z
}

}  // namespace

std::string nifti2Header(const VolumeSequence& seq) {
    const Datatype type = datatypeOf(seq);
    std::string h(Nifti2VoxOffset, '\0');
    put(h, at::SizeofHdr, std::int32_t(Nifti2HeaderBytes));
    std::memcpy(h.data() + at::Magic, "n+2\0\r\n\032\n", 8);
    put(h, at::Datatype, type.code);
    put(h, at::Bitpix, type.bitpix);
    const ivec3 d = seq.geometry.dims;
    const std::int64_t dims[8] = {4, d.x, d.y, d.z, std::int64_t(seq.frameCount()), 1, 1, 1};
    for (int i = 0; i < 8; ++i) put(h, at::Dim + 8 * i, dims[i]);
    const dvec3 s = seq.geometry.spacing;
    const double pixdim[8] = {1.0, s.x, s.y, s.z, seq.frameTimeMs > 0.0 ? seq.frameTimeMs / 1000.0 : 1.0, 1.0, 1.0, 1.0};
    for (int i = 0; i < 8; ++i) put(h, at::Pixdim + 8 * i, pixdim[i]);
    put(h, at::VoxOffset, std::int64_t(Nifti2VoxOffset));
    put(h, at::SclSlope, seq.rescaleSlope);
    put(h, at::SclInter, seq.rescaleIntercept);
    std::memcpy(h.data() + at::Descrip, "phasecast", 9);

    // LPS world -> NIfTI RAS.
    const dmat4 rasFromIndex = glm::scale(dmat4(1.0), dvec3(-1.0, -1.0, 1.0)) * seq.geometry.worldFromIndex();
    put(h, at::QformCode, std::int32_t(1));  // NIFTI_XFORM_SCANNER_ANAT
    put(h, at::SformCode, std::int32_t(2));  // NIFTI_XFORM_ALIGNED_ANAT
    putQform(h, rasFromIndex, s);            // sets pixdim[0] = qfac
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) put(h, at::Srow + 8 * (4 * r + c), rasFromIndex[c][r]);
    return h;
}

}  // namespace phasecast::io
