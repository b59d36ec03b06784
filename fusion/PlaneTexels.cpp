#include "fusion/PlaneTexels.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

namespace {

// Closing (dilate, then erode) of a binary mask with a (2r+1)^2 square: fills the dark
// speckle and blood-pool pixels inside the fan, keeps the fan's outline.
std::vector<std::uint8_t> closeMask(const std::vector<std::uint8_t>& m, int w, int h, int r) {
    const auto pass = [&](const std::vector<std::uint8_t>& in, bool dilate) {
        std::vector<std::uint8_t> tmp(in.size()), out(in.size());
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                std::uint8_t v = dilate ? 0 : 1;
                for (int dx = -r; dx <= r; ++dx) {
                    const int xx = std::clamp(x + dx, 0, w - 1);
                    v = dilate ? std::max(v, in[std::size_t(y) * w + xx]) : std::min(v, in[std::size_t(y) * w + xx]);
                }
                tmp[std::size_t(y) * w + x] = v;
            }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                std::uint8_t v = dilate ? 0 : 1;
                for (int dy = -r; dy <= r; ++dy) {
                    const int yy = std::clamp(y + dy, 0, h - 1);
                    v = dilate ? std::max(v, tmp[std::size_t(yy) * w + x]) : std::min(v, tmp[std::size_t(yy) * w + x]);
                }
                out[std::size_t(y) * w + x] = v;
            }
        return out;
    };
    return pass(pass(m, true), false);
}

}  // namespace

PlaneTexels planeTexels(const VolumeSequence& images, std::size_t frame, SectorMode sector, const Sector& fan) {
    const int w = images.geometry.dims.x, h = images.geometry.dims.y;
    const std::size_t n = std::size_t(w) * std::size_t(h);
    PlaneTexels t;
    t.width = w;
    t.height = h;
    t.colour = images.components >= 3;
    if (t.colour) t.rgba.resize(n * 4);
    else t.valueMask.resize(n * 2);
    std::vector<std::uint8_t> mask(n, 1);
    const auto [lo, hi] = images.valueRange();
    const double scale = hi > lo ? 65535.0 / (hi - lo) : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        bool nonZero = false;
        if (t.colour) {
            for (int c = 0; c < 3; ++c) {
                const double v = images.value(frame, i, c);
                t.rgba[i * 4 + c] = std::uint8_t(std::clamp(std::lround(v), 0L, 255L));
                nonZero |= v != 0.0;
            }
        } else {
            const double v = images.value(frame, i, 0);
            t.valueMask[i * 2] = std::uint16_t(std::clamp(std::lround((v - lo) * scale), 0L, 65535L));
            nonZero = v != 0.0;
        }
        mask[i] = sector == SectorMode::All || nonZero ? 1 : 0;
    }
    if (sector == SectorMode::NonZero) mask = closeMask(mask, w, h, 2);
    if (sector == SectorMode::Fan) {
        PlanePose pose;
        pose.size = {w, h};
        pose.pixelSizeMm = dvec2(images.geometry.spacing);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) mask[std::size_t(y) * w + x] = fan.contains(pose, x, y) ? 1 : 0;
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (t.colour) t.rgba[i * 4 + 3] = mask[i] ? 255 : 0;
        else t.valueMask[i * 2 + 1] = mask[i] ? 65535 : 0;
    }
    return t;
}

PlaneTexelKey planeTexelKey(const PlaneLayer& layer) {
    return {layer.images.get(), layer.sector, layer.sector == SectorMode::Fan ? layer.fan : Sector{}};
}

dvec2 planeWindowTransform(const PlaneLayer& layer) {
    if (!(layer.window > 0.0) || !layer.images || layer.images->components >= 3) return {1.0, 0.0};
    const auto [lo, hi] = layer.images->valueRange();
    const double low = layer.level - 0.5 * layer.window;
    return {(hi - lo) / layer.window, (lo - low) / layer.window};
}

dmat4 planeFromWorld(const dmat4& worldFromTexture) {
    const dvec3 u(worldFromTexture[0]), v(worldFromTexture[1]);
    const dvec3 origin = transformPoint(worldFromTexture, dvec3(0.0, 0.0, 0.5));
    const dvec3 normal = glm::normalize(glm::cross(u, v));
    dmat4 worldFromPlane(1.0);
    worldFromPlane[0] = dvec4(u, 0.0);
    worldFromPlane[1] = dvec4(v, 0.0);
    worldFromPlane[2] = dvec4(normal, 0.0);
    worldFromPlane[3] = dvec4(origin, 1.0);
    return glm::inverse(worldFromPlane);
}

}  // namespace phasecast::fusion
