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

// Gradient shading: central differences one voxel apart along each texture axis...
inline dvec3 gradientDelta(const VolumeLayer& layer) { return 1.0 / dvec3(layer.sequence->geometry.dims); }

// ...taken into a world gradient in transfer units per mm: g = M * (f(tc + d) - f(tc - d)) per
// axis. d/dtc = differences / (2 delta); world = transpose(textureFromWorld's linear part), the
// inverse-transpose of worldFromTexture's, which is right for anisotropic and oblique grids.
inline dmat3 gradientFromDifferences(const VolumeLayer& layer, const dmat4& textureFromWorld) {
    const dvec3 perDifference = 0.5 * dvec3(layer.sequence->geometry.dims) * transferFromTexel(layer).x;
    dmat3 scale(1.0);
    for (int k = 0; k < 3; ++k) scale[k][k] = perDifference[k];
    return glm::transpose(dmat3(textureFromWorld)) * scale;
}

}  // namespace phasecast::fusion
