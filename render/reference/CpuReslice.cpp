#include "render/reference/CpuReslice.h"

#include "fusion/PlaneTexels.h"
#include "fusion/SimulatedUltrasound.h"

#include <cmath>
#include <optional>

namespace phasecast::render::reference {

using namespace fusion;

namespace {

double luminance(const dvec3& c) { return glm::dot(c, dvec3(0.299, 0.587, 0.114)); }

// One layer over `below`, as overlay() in shaders/reslice.comp.
dvec3 overlay(const LayerSliceStyle& s, double param, const dvec3& below, const dvec3& c, double cover, ColorMap map,
              double edge, dvec2 pixelCentre, double mmPerPixel, double g, int viewWidth) {
    const ColorMap tintMap = map == ColorMap::Gray ? ColorMap::Hot : map;
    switch (s.mode) {
    case OverlayMode::Checkerboard:
        return checkerShowsLayer(pixelCentre * mmPerPixel, param) ? glm::mix(below, c, cover) : below;
    case OverlayMode::ColourFusion:
        return glm::mix(dvec3(luminance(below)), colourMapRgb(tintMap, g), cover * s.opacity * g);
    case OverlayMode::Edges: return glm::mix(below, colourMapRgb(tintMap, 0.75), cover * s.opacity * edge);
    case OverlayMode::Swipe: return pixelCentre.x < param * viewWidth ? glm::mix(below, c, cover) : below;
    case OverlayMode::Flicker: return param > 0.5 ? glm::mix(below, c, cover) : below;
    case OverlayMode::Blend: break;
    }
    return glm::mix(below, c, cover * s.opacity);
}

// A volume's windowed gray at a world point, the frames blended as the GPU blends them.
struct VolumeSampler {
    const VolumeAtPhase& at;
    const SliceVolume& style;
    TrilinearSampler sample;
    std::optional<double> gray(const dvec3& world) const {
        const double nan = std::nan("");
        double v = sample(at.frames.a, world, nan);
        if (std::isnan(v)) return std::nullopt;
        if (at.frames.weight > 0.0) v += at.frames.weight * (sample(at.frames.b, world, nan) - v);
        return windowed(v, style.windowHi - style.windowLo, 0.5 * (style.windowLo + style.windowHi));
    }
};

// The plane's RGBA8 texels read as a GL_LINEAR, clamp-to-edge texture: RGBA in [0,1].
struct PlaneSampler {
    int w = 0, h = 0;
    PlaneTexels a, b;
    double weight = 0.0;
    dmat4 planeFromWorld{1.0};
    dvec2 window{1.0, 0.0};
    bool colour = false;
    ColorMap map = ColorMap::Gray;

    dvec4 bilinear(const PlaneTexels& t, dvec2 uv) const {
        const dvec2 p = uv * dvec2(w, h) - 0.5;
        const ivec2 i0(glm::floor(p));
        const dvec2 f = p - dvec2(i0);
        dvec4 out(0.0);
        for (int c = 0; c < 4; ++c) {
            const int dx = c & 1, dy = c >> 1;
            const int x = std::clamp(i0.x + dx, 0, w - 1), y = std::clamp(i0.y + dy, 0, h - 1);
            const double wt = (dx ? f.x : 1 - f.x) * (dy ? f.y : 1 - f.y);
            const std::size_t i = std::size_t(y) * w + x;
            if (t.colour) {
                const std::uint8_t* px = t.rgba.data() + i * 4;
                out += wt * dvec4(px[0], px[1], px[2], px[3]) / 255.0;
            } else {
                // RG16 (value, mask) as the pass reads it: (value, value, value, mask).
                const double v = t.valueMask[i * 2] / 65535.0, m = t.valueMask[i * 2 + 1] / 65535.0;
                out += wt * dvec4(v, v, v, m);
            }
        }
        return out;
    }
    dvec4 texel(const dvec3& world) const {
        const dvec2 uv(transformPoint(planeFromWorld, world));
        if (uv.x < 0 || uv.y < 0 || uv.x > 1 || uv.y > 1) return dvec4(0.0);
        const dvec4 ta = bilinear(a, uv);
        return weight > 0.0 ? glm::mix(ta, bilinear(b, uv), weight) : ta;
    }
    double gray(const dvec4& t) const {
        return colour ? luminance(dvec3(t)) : std::clamp(t.r * window.x + window.y, 0.0, 1.0);
    }
};

std::uint8_t quantize(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

}  // namespace

RgbaImage resliceReference(const Scene& scene, const SceneFrame& frame, const SliceDrawing& d) {
    const SliceGeometry& g = d.geometry;
    std::vector<VolumeSampler> volumes;
    for (const SliceVolume& v : d.volumes) {
        const VolumeAtPhase& at = frame.volumes[v.inFrame];
        volumes.push_back({at, v, TrilinearSampler(*scene.volumes[at.layer].sequence)});
    }
    std::optional<PlaneSampler> plane;
    if (d.plane) {
        const PlaneAtPhase& pl = frame.planes[d.plane->inFrame];
        const PlaneLayer& layer = scene.planes[pl.layer];
        PlaneSampler s;
        s.w = layer.images->geometry.dims.x;
        s.h = layer.images->geometry.dims.y;
        s.a = planeTexels(*layer.images, pl.frames.a, layer.sector, layer.fan);
        s.b = pl.frames.weight > 0.0 ? planeTexels(*layer.images, pl.frames.b, layer.sector, layer.fan) : s.a;
        s.weight = pl.frames.weight;
        s.planeFromWorld = planeFromWorld(pl.worldFromTexture);
        s.window = planeWindowTransform(layer);
        s.colour = layer.images->components >= 3;
        s.map = layer.colorMap;
        plane = std::move(s);
    }
    RgbaImage image(g.size.x, g.size.y);
    for (int y = 0; y < g.size.y; ++y)
        for (int x = 0; x < g.size.x; ++x) {
            const dvec2 centre(x + 0.5, y + 0.5);
            const dvec3 world = g.worldAt(centre);
            dvec3 colour = d.background;
            for (const VolumeSampler& v : volumes) {
                const auto gray = v.gray(world);
                if (!gray) continue;
                const LayerSliceStyle& s = v.style.style;
                double edge = 0.0;
                if (s.mode == OverlayMode::Edges) {
                    const double right = v.gray(world + g.stepRight()).value_or(*gray);
                    const double down = v.gray(world + g.stepDown()).value_or(*gray);
                    edge = edgeStrength(right - *gray, down - *gray);
                }
                colour = overlay(s, v.style.modeParameter, colour, colourMapRgb(s.colorMap, *gray), 1.0, s.colorMap, edge,
                                 centre, g.mmPerPixel, *gray, g.size.x);
            }
            if (plane) {
                const dvec4 t = plane->texel(world);
                if (t.a > 0.0) {
                    const double gray = plane->gray(t);
                    const dvec3 c = plane->colour ? dvec3(t) : colourMapRgb(plane->map, gray);
                    double edge = 0.0;
                    if (d.plane->style.mode == OverlayMode::Edges)
                        edge = edgeStrength(plane->gray(plane->texel(world + g.stepRight())) - gray,
                                            plane->gray(plane->texel(world + g.stepDown())) - gray);
                    colour = overlay(d.plane->style, d.plane->modeParameter, colour, c, t.a,
                                     plane->colour ? ColorMap::Gray : plane->map, edge, centre, g.mmPerPixel, gray, g.size.x);
                }
            }
            for (const ColouredSegment& line : d.lines)
                if (distanceToSegment(centre, line.segment) <= d.lineHalfWidth) colour = line.colour;
            std::uint8_t* px = image.at(x, y);
            for (int c = 0; c < 3; ++c) px[c] = quantize(colour[c]);
            px[3] = 255;
        }
    return image;
}

}  // namespace phasecast::render::reference
