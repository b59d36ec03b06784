#include "fusion/RayPick.h"

#include "fusion/Clipping.h"

#include "fusion/PlaneTexels.h"
#include "fusion/VolumeTexels.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phasecast::fusion {

namespace {

// GL_LINEAR with GL_CLAMP_TO_EDGE along one axis, as the renderer samples.
struct Tap { int i0, i1; double w; };
Tap tap(double coordinate, int size) {
    const double x = coordinate * size - 0.5;
    const double f = std::floor(x);
    return {std::clamp(int(f), 0, size - 1), std::clamp(int(f) + 1, 0, size - 1), x - f};
}

double texel(const VolumeSequence& s, std::size_t frame, int x, int y, int z) {
    const ivec3 d = s.geometry.dims;
    const double physical = s.value(frame, (std::size_t(z) * d.y + y) * d.x + x);
    return texelFromRaw(s.scalarType, (physical - s.rescaleIntercept) / s.rescaleSlope);
}

double trilinear(const VolumeSequence& s, std::size_t frame, const dvec3& tc) {
    const ivec3 d = s.geometry.dims;
    const Tap tx = tap(tc.x, d.x), ty = tap(tc.y, d.y), tz = tap(tc.z, d.z);
    double v = 0.0;
    for (int c = 0; c < 8; ++c) {
        const double w = ((c & 1) ? tx.w : 1 - tx.w) * ((c & 2) ? ty.w : 1 - ty.w) * ((c & 4) ? tz.w : 1 - tz.w);
        if (w != 0.0) v += w * texel(s, frame, (c & 1) ? tx.i1 : tx.i0, (c & 2) ? ty.i1 : ty.i0, (c & 4) ? tz.i1 : tz.i0);
    }
    return v;
}

// The scene's clipping and a layer's own, as the renderer applies them (fusion/Clipping.h).
struct LayerClip {
    ClipSet scene, own;
    LayerClip(const Scene& s, const LayerClipping& layer)
        : scene(sceneClipping(s, std::numeric_limits<std::size_t>::max())),
          own(layerClipping(layer, std::numeric_limits<std::size_t>::max())) {}
    bool survives(const dvec3& x) const { return scene.survives(x) && own.survives(x); }
};

}  // namespace

PickRay rayThroughPixel(const Camera& camera, ivec2 viewport, dvec2 pixel) {
    const RayBasis b = camera.rayBasis(double(viewport.x) / double(viewport.y));
    const double x = (pixel.x + 0.5) / viewport.x * 2.0 - 1.0;
    const double y = 1.0 - (pixel.y + 0.5) / viewport.y * 2.0;
    return {b.eye, glm::normalize(b.forward + x * b.rightStep + y * b.upStep)};
}

std::optional<PickHit> pickVolume(const Scene& scene, const SceneFrame& frame, std::size_t layer, const PickRay& ray,
                                  double threshold) {
    const auto at = std::find_if(frame.volumes.begin(), frame.volumes.end(), [&](const VolumeAtPhase& v) { return v.layer == layer; });
    if (at == frame.volumes.end() || layer >= scene.volumes.size()) return std::nullopt;
    const VolumeLayer& v = scene.volumes[layer];
    const VolumeSequence& s = *v.sequence;
    if (s.components != 1) return std::nullopt;
    // A frame not on the host (still being read: apps/ProgressiveLoad) cannot be picked yet.
    if (!s.frames.at(at->frames.a) || (at->frames.weight != 0.0 && !s.frames.at(at->frames.b))) return std::nullopt;
    const dvec3 o = transformPoint(at->textureFromWorld, ray.origin), d = transformVector(at->textureFromWorld, ray.direction);
    const dvec3 inv = 1.0 / d;
    const dvec3 a = -o * inv, b = (dvec3(1.0) - o) * inv;
    const dvec3 lo = glm::min(a, b), hi = glm::max(a, b);
    const double t0 = std::max({lo.x, lo.y, lo.z, 0.0}), t1 = std::min({hi.x, hi.y, hi.z});
    if (!(t0 < t1)) return std::nullopt;

    const double step = scene.stepMm();
    const std::vector<glm::vec4> table = v.transferFunction.marchTable(v.opacity, step);
    const dvec2 tf = transferFromTexel(v);
    double accumulated = 0.0;
    const LayerClip clip(scene, v.clipping);
    const int steps = std::min(int(std::ceil((t1 - t0) / step)), 1 << 16);
    for (int k = 0; k < steps; ++k) {
        const double t = t0 + (k + 0.5) * step;
        if (t > t1) break;
        const dvec3 world = ray.origin + t * ray.direction;
        if (!clip.survives(world)) continue;
        const dvec3 tc = o + t * d;
        double texelValue = trilinear(s, at->frames.a, tc);
        if (at->frames.weight != 0.0) texelValue = glm::mix(texelValue, trilinear(s, at->frames.b, tc), at->frames.weight);
        const double u = std::clamp(texelValue * tf.x + tf.y, 0.0, 1.0);
        const double x = u * (TransferFunction::TableSize - 1);
        const int i0 = std::min(int(std::floor(x)), TransferFunction::TableSize - 1);
        const int i1 = std::min(i0 + 1, TransferFunction::TableSize - 1);
        const double corrected = glm::mix(double(table[i0].a), double(table[i1].a), x - i0);
        accumulated += (1.0 - accumulated) * corrected;
        if (accumulated >= threshold) return PickHit{world, t};
    }
    return std::nullopt;
}

std::optional<PickHit> pickPlane(const Scene& scene, const SceneFrame& frame, std::size_t layer, const PickRay& ray) {
    const auto at = std::find_if(frame.planes.begin(), frame.planes.end(), [&](const PlaneAtPhase& p) { return p.layer == layer; });
    if (at == frame.planes.end()) return std::nullopt;
    const dmat4 planeFromWorldM = planeFromWorld(at->worldFromTexture);
    const dvec3 po = transformPoint(planeFromWorldM, ray.origin), pd = transformVector(planeFromWorldM, ray.direction);
    if (std::abs(pd.z) < 1e-12) return std::nullopt;
    const double t = -po.z / pd.z;
    const dvec2 uv = dvec2(po) + t * dvec2(pd);
    if (!(t > 0.0 && uv.x >= 0 && uv.y >= 0 && uv.x <= 1 && uv.y <= 1)) return std::nullopt;
    const dvec3 world = ray.origin + t * ray.direction;
    if (!LayerClip(scene, scene.planes[layer].clipping).survives(world)) return std::nullopt;
    return PickHit{world, t};
}

}  // namespace phasecast::fusion
