#include "fusion/FanDetection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phasecast::fusion {

namespace {

using Mask = std::vector<std::uint8_t>;

// Erosion or dilation by a (2r+1)^2 square, separably.
Mask morph(const Mask& in, int w, int h, int r, bool dilate) {
    Mask tmp(in.size()), out(in.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t v = dilate ? 0 : 1;
            for (int d = -r; d <= r; ++d) {
                const int xx = x + d;
                const std::uint8_t s = xx < 0 || xx >= w ? 0 : in[std::size_t(y) * w + xx];
                v = dilate ? std::max(v, s) : std::min(v, s);
            }
            tmp[std::size_t(y) * w + x] = v;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t v = dilate ? 0 : 1;
            for (int d = -r; d <= r; ++d) {
                const int yy = y + d;
                const std::uint8_t s = yy < 0 || yy >= h ? 0 : tmp[std::size_t(yy) * w + x];
                v = dilate ? std::max(v, s) : std::min(v, s);
            }
            out[std::size_t(y) * w + x] = v;
        }
    return out;
}

// The 4-connected components of at least `minShare` of the largest one's size: the scan's parts
// (the near field at the apex can be cut off from the rest by a dark band) without stray specks.
Mask keepLargeComponents(const Mask& m, int w, int h, double minShare) {
    std::vector<int> label(m.size(), 0);
    std::vector<std::size_t> sizes(1, 0), stack;
    for (std::size_t s = 0; s < m.size(); ++s) {
        if (!m[s] || label[s]) continue;
        const int next = int(sizes.size());
        label[s] = next;
        stack.assign(1, s);
        std::size_t size = 0;
        while (!stack.empty()) {
            const std::size_t i = stack.back();
            stack.pop_back();
            ++size;
            const int x = int(i % w), y = int(i / w);
            const auto visit = [&](int xx, int yy) {
                if (xx < 0 || yy < 0 || xx >= w || yy >= h) return;
                const std::size_t j = std::size_t(yy) * w + xx;
                if (m[j] && !label[j]) label[j] = next, stack.push_back(j);
            };
            visit(x - 1, y), visit(x + 1, y), visit(x, y - 1), visit(x, y + 1);
        }
        sizes.push_back(size);
    }
    const std::size_t largest = *std::max_element(sizes.begin(), sizes.end());
    Mask out(m.size(), 0);
    for (std::size_t i = 0; i < m.size(); ++i) out[i] = label[i] && double(sizes[label[i]]) >= minShare * double(largest);
    return out;
}

// The sector of the scan seen from one apex: the edges and radii that hold all but a `trim`
// share of the points at each extreme (mm from the apex; angles from the image's downward axis).
struct SectorFit {
    double area = INFINITY;  // mm^2 of the annular sector
    double left = 0, right = 0, nearMm = 0, farMm = 0;  // radians, mm
};

SectorFit sectorFrom(const dvec2& apexMm, const std::vector<dvec2>& pointsMm, double trim, std::vector<double>& angles,
                     std::vector<double>& radii) {
    angles.clear(), radii.clear();
    for (const dvec2& p : pointsMm) {
        const dvec2 d = p - apexMm;
        angles.push_back(std::atan2(d.x, d.y)), radii.push_back(glm::length(d));
    }
    const std::size_t n = angles.size(), k = std::min(n - 1, std::size_t(trim * double(n)));
    const auto at = [](std::vector<double>& v, std::size_t i) {
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(i), v.end());
        return v[i];
    };
    SectorFit f;
    f.left = at(angles, k), f.right = at(angles, n - 1 - k);
    f.nearMm = at(radii, k), f.farMm = at(radii, n - 1 - k);
    // A fan opens at most 180 degrees, its apex outside the scan.
    if (f.right - f.left < glm::pi<double>()) f.area = 0.5 * (f.right - f.left) * (f.farMm * f.farMm - f.nearMm * f.nearMm);
    return f;
}

// The apex (pixels) whose sector holding the points is smallest: a fan is the least sector that
// holds its scan, and any apex off the true one needs a wider or deeper sector to hold the
// near field's tip and the far arc's corners. A grid over the region's width and up to its height
// above it, refined by halving the step.
dvec2 smallestSectorApex(const PixelBox& b, const dvec2& spacing, const std::vector<dvec2>& pointsMm, double trim) {
    std::vector<double> angles, radii;
    const int width = b.x1 - b.x0 + 1, height = b.y1 - b.y0 + 1;
    int step = std::max(2, std::max(width, height) / 48);
    dvec2 best(0.5 * (b.x0 + b.x1), b.y0 - 1.0);
    double bestArea = INFINITY;
    const auto tryApex = [&](const dvec2& a) {
        const double area = sectorFrom(a * spacing, pointsMm, trim, angles, radii).area;
        if (area < bestArea) bestArea = area, best = a;
    };
    for (int y = b.y0 - height; y <= b.y0; y += step)
        for (int x = b.x0; x <= b.x1; x += step) tryApex(dvec2(x, y));
    for (step /= 2; step >= 1; step /= 2) {
        const dvec2 centre = best;
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx) tryApex(centre + dvec2(dx, dy) * double(step));
    }
    return best;
}

}  // namespace

std::optional<FanDetection> detectFan(const VolumeSequence& images, const FanDetectionOptions& o) {
    const int w = images.geometry.dims.x, h = images.geometry.dims.y;
    if (images.frameCount() < 2 || images.geometry.dims.z != 1) return std::nullopt;
    const std::size_t n = std::size_t(w) * h;
    std::vector<float> lo(n, std::numeric_limits<float>::max()), hi(n, std::numeric_limits<float>::lowest());
    for (std::size_t f = 0; f < images.frameCount(); ++f)
        for (std::size_t i = 0; i < n; ++i) {
            double g = 0.0;
            for (int c = 0; c < std::min(images.components, 3); ++c) g += images.value(f, i, c);
            const float v = float(g / std::min(images.components, 3));
            lo[i] = std::min(lo[i], v), hi[i] = std::max(hi[i], v);
        }
    const auto [vmin, vmax] = images.valueRange();
    const double threshold = o.variationFraction * std::max(vmax - vmin, 1e-12);
    const PixelBox box = o.searchBox.x1 >= o.searchBox.x0 ? o.searchBox : PixelBox{0, 0, w - 1, h - 1};
    Mask varies(n, 0);
    for (int y = std::max(box.y0, 0); y <= std::min(box.y1, h - 1); ++y)
        for (int x = std::max(box.x0, 0); x <= std::min(box.x1, w - 1); ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            varies[i] = hi[i] - lo[i] > threshold;
        }
    // Open away thin lines (an ECG trace, a moving caret), then drop specks. What is left is the
    // scan: grey B-mode tissue and the colour-Doppler box inside it alike, whose edges need not
    // reach the fan's (blood and the near field are dark and still), so the fan is not this
    // region's outline but the smallest sector that holds it.
    Mask m = morph(morph(varies, w, h, o.openingRadius, false), w, h, o.openingRadius, true);
    m = keepLargeComponents(m, w, h, 0.01);
    // The opening also wears the scan's ragged rim (speckle at the fan's edges, the near field's
    // tip) by its radius: what varies next to the parts kept is scan too.
    const Mask near = morph(m, w, h, o.openingRadius + 1, true);
    for (std::size_t i = 0; i < n; ++i) m[i] = near[i] && varies[i];

    FanDetection out;
    out.bounds = {w, h, -1, -1};
    std::size_t count = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (m[std::size_t(y) * w + x]) {
                ++count;
                out.bounds.x0 = std::min(out.bounds.x0, x), out.bounds.x1 = std::max(out.bounds.x1, x);
                out.bounds.y0 = std::min(out.bounds.y0, y), out.bounds.y1 = std::max(out.bounds.y1, y);
            }
    if (out.bounds.x1 < out.bounds.x0 || out.bounds.y1 - out.bounds.y0 < 10) return std::nullopt;
    // At most about 6000 points for the apex search (every k-th pixel of the region), all of them
    // (up to 60000) for the final sector.
    const dvec2 spacing(images.geometry.spacing);
    const auto pointsEvery = [&](std::size_t k) {
        std::vector<dvec2> points;
        std::size_t seen = 0;
        for (int y = out.bounds.y0; y <= out.bounds.y1; ++y)
            for (int x = out.bounds.x0; x <= out.bounds.x1; ++x)
                if (m[std::size_t(y) * w + x] && seen++ % k == 0) points.push_back(dvec2(x, y) * spacing);
        return points;
    };
    // Every point inside: trimming even a few hundredths of a percent takes the sparse speckle at
    // the fan's edges away first, and the smallest sector then narrows and its apex climbs (on the
    // real echo, 36 instead of 40 degrees). Stray pixels are gone with the specks above.
    const double trim = 0.0;
    const dvec2 apex = smallestSectorApex(out.bounds, spacing, pointsEvery(std::max<std::size_t>(1, count / 6000)), trim);
    std::vector<double> angles, radii;
    const SectorFit fit = sectorFrom(apex * spacing, pointsEvery(std::max<std::size_t>(1, count / 60000)), trim, angles, radii);
    if (!std::isfinite(fit.area)) return std::nullopt;
    out.tiltDegrees = glm::degrees(0.5 * (fit.left + fit.right));
    out.sector.enabled = true;
    out.sector.apexPixel = apex;
    out.sector.halfAngleDegrees = glm::degrees(0.5 * (fit.right - fit.left));
    out.sector.nearMm = fit.nearMm;
    out.sector.farMm = fit.farMm;
    out.region = std::move(m);
    return out;
}

}  // namespace phasecast::fusion
