// How a volume frame's raw values become texels and texels become transfer-function
// coordinates. The GPU reads normalized textures (R8, R16, R16_SNORM) or R32F; the CPU
// reference converts the same way, so that both classify identically.
#pragma once

#include "fusion/Scene.h"

#include <algorithm>

namespace phasecast::fusion {

// The texel value the GPU reads for a raw voxel value (normalized formats divide by their
// maximum; signed ones clamp at -1 as OpenGL does).
inline double texelFromRaw(ScalarType type, double raw) {
    const double m = normalizedMax(type);
    const double t = raw / m;
    return (type == ScalarType::Int8 || type == ScalarType::Int16) ? std::max(t, -1.0) : t;
}

// Transfer coordinate u in [0,1] across the layer's transfer function = texel * x + y.
inline dvec2 transferFromTexel(const VolumeLayer& layer) {
    const VolumeSequence& s = *layer.sequence;
    const double lo = layer.transferFunction.lo(), hi = layer.transferFunction.hi();
    const double span = hi > lo ? hi - lo : 1.0;
    const double m = normalizedMax(s.scalarType);
    return {m * s.rescaleSlope / span, (s.rescaleIntercept - lo) / span};
}

}  // namespace phasecast::fusion
