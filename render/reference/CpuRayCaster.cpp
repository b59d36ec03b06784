#include "render/reference/CpuRayCaster.h"

#include "bindings.glsl"
#include "fusion/Clipping.h"
#include "fusion/PlaneTexels.h"
#include "fusion/VolumeTexels.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

namespace phasecast::render::reference {

using namespace fusion;

namespace {

float jitterOffset(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
    std::uint32_t h = x * 1973u + y * 9277u + seed * 26699u;
    h = (h ^ 61u) ^ (h >> 16);
    h *= 9u;
    h = h ^ (h >> 4);
    h *= 0x27d4eb2du;
    h = h ^ (h >> 15);
    return float(h >> 8) * (1.0f / 16777216.0f);
}

// GL_LINEAR with GL_CLAMP_TO_EDGE along one axis: the two texels and the weight of the second.
struct Tap { int i0, i1; double w; };
Tap tap(double coordinate, int size) {
    const double x = coordinate * size - 0.5;
    const double f = std::floor(x);
    return {std::clamp(int(f), 0, size - 1), std::clamp(int(f) + 1, 0, size - 1), x - f};
}

struct VolumeSampler {
    const VolumeSequence* seq;
    std::size_t frameA, frameB;
    double blend;
    dmat4 textureFromWorld;
    dvec2 tfFromTexel;
    const std::vector<glm::vec4>* table;  // TransferFunction::marchTable: opacity already step-corrected
    double unitStepsPerStep;
    Shading shading;
    dvec3 gradientDelta;
    dmat3 gradientFromDifferences;
    ClipSet clipping;  // the layer's own

    double texel(std::size_t frame, int x, int y, int z) const {
        const ivec3 d = seq->geometry.dims;
        const std::size_t i = (std::size_t(z) * d.y + y) * d.x + x;
        const double physical = seq->value(frame, i);
        const double raw = (physical - seq->rescaleIntercept) / seq->rescaleSlope;
        return texelFromRaw(seq->scalarType, raw);
    }
    double fetch(std::size_t frame, const dvec3& tc) const {
        const ivec3 d = seq->geometry.dims;
        const Tap tx = tap(tc.x, d.x), ty = tap(tc.y, d.y), tz = tap(tc.z, d.z);
        double v = 0.0;
        for (int c = 0; c < 8; ++c) {
            const double w = ((c & 1) ? tx.w : 1 - tx.w) * ((c & 2) ? ty.w : 1 - ty.w) * ((c & 4) ? tz.w : 1 - tz.w);
            if (w == 0.0) continue;
            v += w * texel(frame, (c & 1) ? tx.i1 : tx.i0, (c & 2) ? ty.i1 : ty.i0, (c & 4) ? tz.i1 : tz.i0);
        }
        return v;
    }
    double texel(const dvec3& tc) const {
        double t = fetch(frameA, tc);
        if (blend != 0.0) t = glm::mix(t, fetch(frameB, tc), blend);
        return t;
    }
    dvec4 classifyTexel(double t) const {
        const double u = std::clamp(t * tfFromTexel.x + tfFromTexel.y, 0.0, 1.0);
        const double x = u * (PC_TF_SIZE - 1);
        const int i0 = std::min(int(std::floor(x)), PC_TF_SIZE - 1), i1 = std::min(i0 + 1, PC_TF_SIZE - 1);
        return glm::mix(dvec4((*table)[i0]), dvec4((*table)[i1]), x - i0);
    }
    // Blinn-Phong with the headlight, as shaders/raycast/shading.glsl.
    dvec3 shade(const dvec3& tc, const dvec3& rgb, const dvec3& light, const dvec3& halfway) const {
        dvec3 differences;
        for (int k = 0; k < 3; ++k) {
            dvec3 h(0.0);
            h[k] = gradientDelta[k];
            differences[k] = texel(tc + h) - texel(tc - h);
        }
        const dvec3 g = gradientFromDifferences * differences;
        const double magnitude = glm::length(g);
        if (magnitude < 1e-6) return rgb;
        const dvec3 n = g / magnitude;
        const double diffuse = std::abs(glm::dot(n, light));
        const double specular = std::pow(std::abs(glm::dot(n, halfway)), shading.shininess);
        const dvec3 lit = rgb * (shading.ambient + shading.diffuse * diffuse) + shading.specular * specular;
        return glm::mix(rgb, lit, std::min(magnitude / PC_SURFACE_GRADIENT, 1.0));
    }
    dvec4 classify(const dvec3& tc, const dvec3& light, const dvec3& halfway) const {
        dvec4 c = classifyTexel(texel(tc));
        if (shading.enabled && c.a > 0.0) c = dvec4(shade(tc, dvec3(c), light, halfway), c.a);
        return c;
    }
    // Opacity of a MIP/MinIP extreme: the layer's own, the table's step correction undone.
    dvec4 classifyProjected(double t) const {
        dvec4 c = classifyTexel(t);
        c.a = 1.0 - std::pow(std::max(1.0 - c.a, 0.0), unitStepsPerStep);
        return c;
    }
};

// Independent absorbers with opacity-weighted colour, as sampleVolumes() in the shader.
struct Absorbers {
    double transparency = 1.0, alphaSum = 0.0;
    dvec3 colour{0.0};
    void add(const dvec4& c) {
        transparency *= 1.0 - c.a;
        colour += c.a * dvec3(c);
        alphaSum += c.a;
    }
    dvec4 sample() const { return alphaSum > 0.0 ? dvec4(colour / alphaSum, 1.0 - transparency) : dvec4(0.0); }
};

struct PlaneSampler {
    const PlaneTexels* texA;
    const PlaneTexels* texB;
    int w, h;
    double blend;
    dmat4 planeFromWorld;
    dvec2 window;
    double opacity;
    int colourMap;

    // Bilinear as GL_LINEAR: RGBA8 for colour frames, RG16 (value, mask) for gray ones, which
    // read as (value, mask, 0, 1) as an RG texture does.
    dvec4 fetch(const PlaneTexels& tex, const dvec2& uv) const {
        const Tap tx = tap(uv.x, w), ty = tap(uv.y, h);
        dvec4 v(0.0);
        for (int c = 0; c < 4; ++c) {
            const double wt = ((c & 1) ? tx.w : 1 - tx.w) * ((c & 2) ? ty.w : 1 - ty.w);
            const int x = (c & 1) ? tx.i1 : tx.i0, y = (c & 2) ? ty.i1 : ty.i0;
            const std::size_t i = std::size_t(y) * w + x;
            if (tex.colour) {
                const std::uint8_t* p = tex.rgba.data() + i * 4;
                v += wt * dvec4(p[0], p[1], p[2], p[3]) / 255.0;
            } else {
                v += wt * dvec4(tex.valueMask[i * 2] / 65535.0, tex.valueMask[i * 2 + 1] / 65535.0, 0.0, 1.0);
            }
        }
        return v;
    }
    dvec4 shade(const dvec2& uv) const {
        dvec4 t = fetch(*texA, uv);
        if (blend != 0.0) t = glm::mix(t, fetch(*texB, uv), blend);
        if (colourMap < 0) return {dvec3(t), t.a * opacity};
        const double g = std::clamp(t.r * window.x + window.y, 0.0, 1.0);
        return {colourMapRgb(ColorMap(colourMap), g), t.g * opacity};  // the mask beside the value
    }
};

void compositeUnder(dvec4& acc, const dvec4& c) {
    const double w = (1.0 - acc.a) * c.a;
    acc += dvec4(w * dvec3(c), w);
}

// The frame's samplers, clipping and light, set up once; march() is one pixel's ray.
class ReferenceMarch {
public:
    ReferenceMarch(const Scene& scene, const SceneFrame& frame, double aspect)
        : scene_(scene), basis_(scene.camera.rayBasis(aspect)), step_(scene.stepMm()),
          clips_(sceneClipping(scene, PC_MAX_CLIP_PLANES)), light_(-glm::normalize(basis_.forward)) {
        for (const auto& v : frame.volumes) {
            const VolumeLayer& layer = scene.volumes[v.layer];
            tables_.push_back(layer.transferFunction.marchTable(layer.opacity, step_));
        }
        for (std::size_t i = 0; i < frame.volumes.size(); ++i) {
            const VolumeAtPhase& v = frame.volumes[i];
            const VolumeLayer& layer = scene.volumes[v.layer];
            // The GPU reads the same in float: round the gradient matrix the same way.
            volumes_.push_back({layer.sequence.get(), v.frames.a, v.frames.b, v.frames.weight, v.textureFromWorld,
                                transferFromTexel(layer), &tables_[i], layer.transferFunction.unitDistanceMm / step_,
                                layer.shading, gradientDelta(layer),
                                dmat3(glm::mat3(gradientFromDifferences(layer, v.textureFromWorld))),
                                layerClipping(layer.clipping, PC_MAX_CLIP_PLANES)});
        }
        for (const auto& p : frame.planes) {
            const PlaneLayer& layer = scene.planes[p.layer];
            for (std::size_t f : {p.frames.a, p.frames.b})
                if (!texels_.count({p.layer, f})) texels_[{p.layer, f}] = planeTexels(*layer.images, f, layer.sector, layer.fan);
        }
        for (const auto& p : frame.planes) {
            const PlaneLayer& layer = scene.planes[p.layer];
            planes_.push_back({&texels_[{p.layer, p.frames.a}], &texels_[{p.layer, p.frames.b}], layer.images->geometry.dims.x,
                               layer.images->geometry.dims.y, p.frames.weight, planeFromWorld(p.worldFromTexture),
                               planeWindowTransform(layer), layer.opacity,
                               layer.images->components >= 3 ? -1 : int(layer.colorMap)});
            planeClipping_.push_back(layerClipping(layer.clipping, PC_MAX_CLIP_PLANES));
        }
    }
    ReferenceMarch(const ReferenceMarch&) = delete;  // the samplers point into the tables and texels
    ReferenceMarch& operator=(const ReferenceMarch&) = delete;

    const RayBasis& basis() const { return basis_; }

    // The composited colour and opacity along the ray from the eye through `dir`; (x, y) is the
    // pixel in window coordinates (bottom-up), for the jitter hash.
    // `samples` counts the volume samples taken (what the GPU's COUNT_SAMPLES variant counts).
    dvec4 march(const dvec3& dir, std::uint32_t x, std::uint32_t y, std::uint64_t& samples) const {
        const dvec3 eye = basis_.eye;
        Span span;
        std::vector<Ray> rays = enterVolumes(eye, dir, span);
        std::vector<Hit> hits = hitPlanes(eye, dir, span);
        span.t0 = std::max(span.t0, 0.0);
        clips_.clipInterval(eye, dir, span.t0, span.t1);
        const RenderMode mode = scene_.render.mode;
        const double termination = scene_.render.terminationOpacity;
        const dvec3 halfway = glm::normalize(light_ - dir);
        dvec4 acc(0.0);
        std::size_t nextHit = 0;
        const double noSample = mode == RenderMode::MaximumIntensity ? -1e30 : 1e30;
        std::vector<double> extremes(volumes_.size(), noSample);
        if (span.t0 < span.t1) {
            const double offset = scene_.render.jitter ? jitterOffset(x, y, scene_.render.jitterSeed) : 0.5;
            const int steps = std::min(int(std::ceil((span.t1 - span.t0) / step_)), 16384);
            for (int k = 0; k < steps; ++k) {
                const double t = span.t0 + (k + offset) * step_;
                if (t > span.t1) break;
                for (; nextHit < hits.size() && hits[nextHit].t <= t; ++nextHit)
                    compositeUnder(acc, planes_[hits[nextHit].index].shade(hits[nextHit].uv));
                if (!volumes_.empty()) ++samples;
                if (!volumes_.empty() && mode != RenderMode::Composite) project(rays, t, mode, extremes);
                else if (!volumes_.empty()) compositeUnder(acc, sampleVolumes(rays, t, halfway));
                if (acc.a >= termination) break;
            }
        }
        for (; acc.a < termination && nextHit < hits.size(); ++nextHit)
            compositeUnder(acc, planes_[hits[nextHit].index].shade(hits[nextHit].uv));
        if (mode != RenderMode::Composite) {
            Absorbers projected;
            for (std::size_t i = 0; i < volumes_.size(); ++i)
                if (extremes[i] != noSample) projected.add(volumes_[i].classifyProjected(extremes[i]));
            compositeUnder(acc, projected.sample());
        }
        return acc;
    }

private:
    struct Span { double t0 = 1e30, t1 = -1e30; };
    struct Ray { dvec3 origin, dir; double t0, t1; };  // per volume: texture origin, direction, interval
    struct Hit { double t; dvec2 uv; std::size_t index; };

    // Each volume's texture-space ray and interval (its box, cut by its own clipping); the span
    // grows to cover them.
    std::vector<Ray> enterVolumes(const dvec3& eye, const dvec3& dir, Span& span) const {
        std::vector<Ray> rays;
        for (const auto& v : volumes_) {
            const dvec3 o = transformPoint(v.textureFromWorld, eye), d = transformVector(v.textureFromWorld, dir);
            const dvec3 inv = 1.0 / d;
            const dvec3 a = -o * inv, b = (dvec3(1.0) - o) * inv;
            const dvec3 lo = glm::min(a, b), hi = glm::max(a, b);
            double e = std::max({lo.x, lo.y, lo.z}), l = std::min({hi.x, hi.y, hi.z});
            v.clipping.clipInterval(eye, dir, e, l);
            if (e < l) {
                span.t0 = std::min(span.t0, e);
                span.t1 = std::max(span.t1, l);
            }
            rays.push_back({o, d, e, l});
        }
        return rays;
    }
    // The plane hits that survive the scene's and their own clipping, front to back.
    std::vector<Hit> hitPlanes(const dvec3& eye, const dvec3& dir, Span& span) const {
        std::vector<Hit> hits;
        for (std::size_t i = 0; i < planes_.size(); ++i) {
            const dvec3 po = transformPoint(planes_[i].planeFromWorld, eye), pd = transformVector(planes_[i].planeFromWorld, dir);
            if (std::abs(pd.z) < 1e-12) continue;
            const double t = -po.z / pd.z;
            const dvec2 uv = dvec2(po) + t * dvec2(pd);
            const dvec3 x = eye + t * dir;
            if (t > 0.0 && uv.x >= 0 && uv.y >= 0 && uv.x <= 1 && uv.y <= 1 && clips_.survives(x) && planeClipping_[i].survives(x)) {
                hits.push_back({t, uv, i});
                span.t0 = std::min(span.t0, t);
                span.t1 = std::max(span.t1, t);
            }
        }
        std::stable_sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
        return hits;
    }
    dvec4 sampleVolumes(const std::vector<Ray>& rays, double t, const dvec3& halfway) const {
        dvec4 best(0.0);
        Absorbers absorbers;
        for (std::size_t i = 0; i < volumes_.size(); ++i) {
            if (!(t >= rays[i].t0 && t <= rays[i].t1)) continue;
            const dvec4 c = volumes_[i].classify(rays[i].origin + t * rays[i].dir, light_, halfway);
            if (c.a > best.a) best = c;
            absorbers.add(c);
        }
        return scene_.render.overlap == OverlapMode::MaxOpacity ? best : absorbers.sample();
    }
    void project(const std::vector<Ray>& rays, double t, RenderMode mode, std::vector<double>& extremes) const {
        for (std::size_t i = 0; i < volumes_.size(); ++i) {
            if (!(t >= rays[i].t0 && t <= rays[i].t1)) continue;
            const double v = volumes_[i].texel(rays[i].origin + t * rays[i].dir);
            extremes[i] = mode == RenderMode::MaximumIntensity ? std::max(extremes[i], v) : std::min(extremes[i], v);
        }
    }

    const Scene& scene_;
    RayBasis basis_;
    double step_;
    ClipSet clips_;
    dvec3 light_;
    std::vector<std::vector<glm::vec4>> tables_;
    std::vector<VolumeSampler> volumes_;
    std::map<std::pair<std::size_t, std::size_t>, PlaneTexels> texels_;
    std::vector<PlaneSampler> planes_;
    std::vector<ClipSet> planeClipping_;  // each plane's own
};

}  // namespace

RgbaImage renderReference(const Scene& scene, const SceneFrame& frame, ivec2 size, std::uint64_t* samplesTaken) {
    std::atomic<std::uint64_t> samples{0};
    const ReferenceMarch march(scene, frame, double(size.x) / double(size.y));
    const RayBasis& basis = march.basis();
    RgbaImage image(size.x, size.y);
    const auto renderRow = [&](int row) {
        const int y = size.y - 1 - row;  // OpenGL's window y runs bottom-up
        std::uint64_t rowSamples = 0;
        for (int x = 0; x < size.x; ++x) {
            const dvec2 ndc((x + 0.5) / size.x * 2.0 - 1.0, (y + 0.5) / size.y * 2.0 - 1.0);
            const dvec3 dir = glm::normalize(basis.forward + ndc.x * basis.rightStep + ndc.y * basis.upStep);
            const dvec4 acc = march.march(dir, std::uint32_t(x), std::uint32_t(y), rowSamples);
            const dvec3 rgb = dvec3(acc) + (1.0 - acc.a) * scene.render.background;
            std::uint8_t* out = image.at(x, row);
            for (int c = 0; c < 3; ++c) out[c] = std::uint8_t(std::lround(std::clamp(rgb[c], 0.0, 1.0) * 255.0));
            out[3] = 255;
        }
        samples += rowSamples;
    };
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int row = int(t); row < size.y; row += int(threads)) renderRow(row);
        });
    for (auto& th : pool) th.join();
    if (samplesTaken) *samplesTaken = samples;
    return image;
}

}  // namespace phasecast::render::reference
