// A NIfTI-1 / NIfTI-2 writer for tests, written from nifti1.h / nifti2.h and independent of the
// reader: int16 or uint16 frames of a VolumeSequence, placed by a qform (a left-handed grid as
// qfac = -1, the voxels kept in their order) and optionally an sform, little- or big-endian.
// The header bytes are returned so that tests can compress them, split them into several gzip
// members or append bytes.
#pragma once

#include "fusion/VolumeSequence.h"

#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <cstring>
#include <string>

namespace phasecast::test {

struct NiftiWriteOptions {
    int version = 1;        // 1 (348-byte header) or 2 (540-byte)
    bool sform = false;     // also write the sform (code 1), same matrix as the qform
    bool bigEndian = false;
};

namespace nifti_detail {
template <typename T> void put(std::string& h, std::size_t offset, T v, bool swap) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (swap)
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(h.data() + offset, b, sizeof(T));
}
}  // namespace nifti_detail

// The bytes of a single-file NIfTI (.nii) holding every frame of `s` (int16/uint16, 1 component).
inline std::string niftiBytes(const fusion::VolumeSequence& s, const NiftiWriteOptions& o = {}) {
    using nifti_detail::put;
    const bool two = o.version == 2, sw = o.bigEndian;
    const std::size_t headerSize = two ? 540 : 348, voxOffset = two ? 544 : 352;
    std::string h(voxOffset, '\0');
    const auto& g = s.geometry;
    // RAS from LPS; a left-handed grid is written with qfac = -1 and its k axis negated in R.
    const dmat3 rasFromLps(dvec3(-1, 0, 0), dvec3(0, -1, 0), dvec3(0, 0, 1));
    dmat3 r = rasFromLps * g.direction;
    const double qfac = glm::determinant(r) < 0.0 ? -1.0 : 1.0;
    r[2] *= qfac;
    glm::dquat q = glm::quat_cast(r);
    if (q.w < 0.0) q = -q;
    const dvec3 origin = rasFromLps * g.origin;
    const dmat3 steps(r[0] * g.spacing.x, r[1] * g.spacing.y, r[2] * (qfac * g.spacing.z));
    const std::int64_t dims[8] = {s.frameCount() > 1 ? 4 : 3, g.dims.x, g.dims.y, g.dims.z, std::int64_t(s.frameCount()), 1, 1, 1};
    const double pixdim[8] = {qfac, g.spacing.x, g.spacing.y, g.spacing.z, s.frameTimeMs > 0 ? s.frameTimeMs / 1000.0 : 1.0, 0, 0, 0};
    const short datatype = s.scalarType == fusion::ScalarType::UInt16 ? 512 : 4;
    const auto real = [&](std::size_t offset1, std::size_t offset2, double v) {
        if (two) put<double>(h, offset2, v, sw);
        else put<float>(h, offset1, float(v), sw);
    };
    put<std::int32_t>(h, 0, std::int32_t(headerSize), sw);
    if (two) std::memcpy(h.data() + 4, "n+2\0\r\n\032\n", 8);
    else std::memcpy(h.data() + 344, "n+1\0", 4);
    for (int i = 0; i < 8; ++i) {
        if (two) put<std::int64_t>(h, 16 + 8 * i, dims[i], sw);
        else put<std::int16_t>(h, 40 + 2 * i, std::int16_t(dims[i]), sw);
        real(76 + 4 * i, 104 + 8 * i, pixdim[i]);
    }
    put<std::int16_t>(h, two ? 12 : 70, datatype, sw);
    put<std::int16_t>(h, two ? 14 : 72, 16, sw);
    if (two) put<std::int64_t>(h, 168, std::int64_t(voxOffset), sw);
    else put<float>(h, 108, float(voxOffset), sw);
    real(112, 176, s.rescaleSlope);
    real(116, 184, s.rescaleIntercept);
    const int units = 2 | 8;  // mm, seconds
    if (two) put<std::int32_t>(h, 500, units, sw);
    else h[123] = char(units);
    if (two) {
        put<std::int32_t>(h, 344, 1, sw);
        put<std::int32_t>(h, 348, o.sform ? 1 : 0, sw);
    } else {
        put<std::int16_t>(h, 252, 1, sw);
        put<std::int16_t>(h, 254, std::int16_t(o.sform ? 1 : 0), sw);
    }
    const double quatern[6] = {q.x, q.y, q.z, origin.x, origin.y, origin.z};
    for (int i = 0; i < 6; ++i) real(256 + 4 * i, 352 + 8 * i, quatern[i]);
    if (o.sform)
        for (int row = 0; row < 3; ++row)
            for (int c = 0; c < 4; ++c) real(280 + 16 * row + 4 * c, 400 + 32 * row + 8 * c, c < 3 ? steps[c][row] : origin[row]);
    std::string data;
    for (const auto& f : s.frames) data.append(reinterpret_cast<const char*>(f->data()), f->size());
    if (sw)
        for (std::size_t i = 0; i + 1 < data.size(); i += 2) std::swap(data[i], data[i + 1]);
    return h + data;
}

// The mirror image of a sequence's grid: the same voxels in the world, the k order reversed, so
// that its direction matrix has the opposite handedness.
inline fusion::VolumeSequence reversedSlices(const fusion::VolumeSequence& s) {
    fusion::VolumeSequence out = s;
    auto& g = out.geometry;
    g.origin = s.geometry.origin + s.geometry.direction[2] * (s.geometry.spacing.z * (g.dims.z - 1));
    g.direction[2] = -s.geometry.direction[2];
    const std::size_t slice = s.bytesPerFrame() / std::size_t(g.dims.z);
    out.frames.clear();
    for (const auto& f : s.frames) {
        auto data = std::make_shared<std::vector<std::byte>>(f->size());
        for (int k = 0; k < g.dims.z; ++k)
            std::memcpy(data->data() + std::size_t(k) * slice, f->data() + std::size_t(g.dims.z - 1 - k) * slice, slice);
        out.frames.push_back(data);
    }
    return out;
}

}  // namespace phasecast::test
