#include "fusion/VolumeSequence.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace phasecast::fusion {

std::size_t bytesPerScalar(ScalarType type) {
    switch (type) {
    case ScalarType::UInt8:
    case ScalarType::Int8: return 1;
    case ScalarType::UInt16:
    case ScalarType::Int16: return 2;
    case ScalarType::Float32: return 4;
    }
    return 1;
}

const char* scalarTypeName(ScalarType type) {
    switch (type) {
    case ScalarType::UInt8: return "uint8";
    case ScalarType::Int8: return "int8";
    case ScalarType::UInt16: return "uint16";
    case ScalarType::Int16: return "int16";
    case ScalarType::Float32: return "float32";
    }
    return "?";
}

double normalizedMax(ScalarType type) {
    switch (type) {
    case ScalarType::UInt8: return 255.0;
    case ScalarType::Int8: return 127.0;
    case ScalarType::UInt16: return 65535.0;
    case ScalarType::Int16: return 32767.0;
    case ScalarType::Float32: return 1.0;
    }
    return 1.0;
}

const char* phaseSourceName(PhaseSource source) {
    switch (source) {
    case PhaseSource::EvenlySpaced: return "evenly spaced over one cycle";
    case PhaseSource::FileTiming: return "frame time in the file";
    case PhaseSource::TriggerTime: return "DICOM trigger time";
    case PhaseSource::Timestamps: return "timestamps with heart rate";
    case PhaseSource::AcdcInfo: return "ACDC Info.cfg (NbFrame, ED/ES)";
    case PhaseSource::Scene: return "scene file";
    case PhaseSource::MarkedRPeaks: return "R peaks marked by the user";
    }
    return "?";
}

dmat4 VolumeGeometry::worldFromIndex() const {
    dmat4 m(1.0);
    for (int c = 0; c < 3; ++c)
        m[c] = dvec4(direction[c] * spacing[c], 0.0);
    m[3] = dvec4(origin, 1.0);
    return m;
}

dmat4 VolumeGeometry::worldFromTexture() const {
    // index = tex * dims - 0.5
    dmat4 indexFromTexture(1.0);
    for (int c = 0; c < 3; ++c) indexFromTexture[c][c] = dims[c];
    indexFromTexture[3] = dvec4(-0.5, -0.5, -0.5, 1.0);
    return worldFromIndex() * indexFromTexture;
}

std::size_t VolumeGeometry::voxelCount() const {
    return std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z);
}

std::pair<dvec3, dvec3> VolumeGeometry::worldBounds() const {
    const dmat4 m = worldFromTexture();
    dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (int i = 0; i < 8; ++i) {
        const dvec3 p = transformPoint(m, dvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return {lo, hi};
}

std::size_t VolumeSequence::bytesPerFrame() const {
    return geometry.voxelCount() * std::size_t(components) * bytesPerScalar(scalarType);
}

bool VolumeSequence::frameMissing(std::size_t k) const {
    return std::binary_search(missingFrames.begin(), missingFrames.end(), k);
}

double VolumeSequence::value(std::size_t frame, std::size_t voxel, int component) const {
    const std::byte* p = frames[frame]->data() +
                         (voxel * std::size_t(components) + std::size_t(component)) * bytesPerScalar(scalarType);
    double raw = 0.0;
    switch (scalarType) {
    case ScalarType::UInt8: raw = double(std::uint8_t(*p)); break;
    case ScalarType::Int8: raw = double(std::int8_t(*p)); break;
    case ScalarType::UInt16: { std::uint16_t v; std::memcpy(&v, p, 2); raw = v; break; }
    case ScalarType::Int16: { std::int16_t v; std::memcpy(&v, p, 2); raw = v; break; }
    case ScalarType::Float32: { float v; std::memcpy(&v, p, 4); raw = v; break; }
    }
    return raw * rescaleSlope + rescaleIntercept;
}

std::pair<double, double> VolumeSequence::valueRange() const {
    if (rangeValid_) return range_;
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    const std::size_t n = geometry.voxelCount() * std::size_t(components);
    // Frames not on the host (still arriving, or dropped after upload: apps/ProgressiveLoad) are
    // left out, and such a range is not kept: it is over the frames there are.
    bool all = true;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        if (!frames[f]) {
            all = false;
            continue;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const double v = value(f, i / components, int(i % components));
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
    }
    if (lo > hi) lo = hi = 0.0;
    if (!all) return {lo, hi};
    range_ = {lo, hi};
    rangeValid_ = true;
    return range_;
}

void VolumeSequence::setEvenPhases() {
    framePhases.resize(frames.size());
    for (std::size_t k = 0; k < frames.size(); ++k) framePhases[k] = double(k) / double(frames.size());
    phaseSource = PhaseSource::EvenlySpaced;
    cycleMs = 0.0;
    cycleAssumed = false;
}

void VolumeSequence::validate() const {
    validateHeader();
    for (const auto& f : frames)
        if (!f || f->size() != bytesPerFrame()) throw std::invalid_argument("frames: frame size does not match dims and type");
}

void VolumeSequence::validateHeader() const {
    const auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
    for (int c = 0; c < 3; ++c) {
        if (geometry.dims[c] < 1) fail("dims: every dimension must be at least 1");
        if (!(std::isfinite(geometry.spacing[c]) && geometry.spacing[c] > 0.0))
            fail("spacing: must be positive and finite");
        if (!std::isfinite(geometry.origin[c])) fail("origin: must be finite");
    }
    for (int c = 0; c < 3; ++c) {
        const double len = glm::length(geometry.direction[c]);
        if (!(std::abs(len - 1.0) < 1e-3)) fail("direction: columns must be unit vectors");
    }
    if (std::abs(glm::determinant(geometry.direction)) < 1e-3) fail("direction: axes are degenerate");
    if (components < 1 || components > 4) fail("components: expected 1 to 4");
    if (frames.empty()) fail("frames: no frame");
    if (framePhases.size() != frames.size()) fail("framePhases: one phase per frame expected");
    for (double p : framePhases)
        if (!(p >= 0.0 && p < 1.0)) fail("framePhases: phases must lie in [0,1)");
}

}  // namespace phasecast::fusion
