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

// The largest 4-connected component.
Mask largestComponent(const Mask& m, int w, int h) {
    std::vector<int> label(m.size(), 0);
    std::vector<std::size_t> stack;
    int best = 0, next = 0;
    std::size_t bestSize = 0;
    for (std::size_t s = 0; s < m.size(); ++s) {
        if (!m[s] || label[s]) continue;
        label[s] = ++next;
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
        if (size > bestSize) bestSize = size, best = next;
    }
    Mask out(m.size(), 0);
    for (std::size_t i = 0; i < m.size(); ++i) out[i] = best && label[i] == best;
    return out;
}

// Least-squares x = a + b y through (y, x) pairs, refitted once without the worst fifth.
dvec2 fitSide(std::vector<dvec2> yx) {
    dvec2 line(0.0);
    for (int pass = 0; pass < 2; ++pass) {
        double n = 0, sy = 0, sx = 0, syy = 0, syx = 0;
        for (const dvec2& p : yx) n += 1, sy += p.x, sx += p.y, syy += p.x * p.x, syx += p.x * p.y;
        const double det = n * syy - sy * sy;
        if (!(n >= 2) || det == 0.0) return line;
        line.y = (n * syx - sy * sx) / det;
        line.x = (sx - line.y * sy) / n;
        std::sort(yx.begin(), yx.end(), [&](const dvec2& p, const dvec2& q) {
            return std::abs(p.y - line.x - line.y * p.x) < std::abs(q.y - line.x - line.y * q.x);
        });
        yx.resize(yx.size() - yx.size() / 5);
    }
    return line;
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
    // Close the dark blood pool and unchanging specks inside the fan (gaps up to 8 pixels: a
    // trace or label nearer than that to the fan joins it), then open away thin lines.
    Mask m = morph(morph(varies, w, h, 4, true), w, h, 4, false);
    m = morph(morph(m, w, h, o.openingRadius, false), w, h, o.openingRadius, true);
    m = largestComponent(m, w, h);

    FanDetection out;
    out.bounds = {w, h, -1, -1};
    std::vector<int> left(h, -1), right(h, -1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (m[std::size_t(y) * w + x]) {
                if (left[y] < 0) left[y] = x;
                right[y] = x;
                out.bounds.x0 = std::min(out.bounds.x0, x), out.bounds.x1 = std::max(out.bounds.x1, x);
                out.bounds.y0 = std::min(out.bounds.y0, y), out.bounds.y1 = std::max(out.bounds.y1, y);
            }
    if (out.bounds.x1 < out.bounds.x0 || out.bounds.y1 - out.bounds.y0 < 10) return std::nullopt;
    // The straight sides run from near the apex to where the far arc begins; the upper part of
    // the region's height is safely within them.
    const int height = out.bounds.y1 - out.bounds.y0;
    std::vector<dvec2> leftPoints, rightPoints;
    for (int y = out.bounds.y0 + height / 10; y <= out.bounds.y0 + height / 2; ++y)
        if (left[y] >= 0) leftPoints.push_back({double(y), double(left[y])}), rightPoints.push_back({double(y), double(right[y])});
    const dvec2 l = fitSide(leftPoints), r = fitSide(rightPoints);
    // Sides x = a + b y cross at the apex; b is the tangent of each side's angle from vertical.
    if (!(r.y - l.y > 1e-3)) return std::nullopt;
    const double apexY = (l.x - r.x) / (r.y - l.y);
    const dvec2 apex(l.x + l.y * apexY, apexY);
    const double angleLeft = std::atan(l.y), angleRight = std::atan(r.y);
    out.tiltDegrees = glm::degrees(0.5 * (angleLeft + angleRight));
    out.sector.enabled = true;
    out.sector.apexPixel = apex;
    out.sector.halfAngleDegrees = glm::degrees(0.5 * (angleRight - angleLeft));
    // Radii in mm: per degree of beam angle the nearest and farthest pixel of the region, and
    // the median of those over the angles (robust to a stray blob touching one side).
    const dvec2 spacing(images.geometry.spacing);
    const int bins = std::max(1, int(2.0 * out.sector.halfAngleDegrees));
    std::vector<double> nearest(bins, INFINITY), farthest(bins, -INFINITY);
    for (int y = out.bounds.y0; y <= out.bounds.y1; ++y)
        for (int x = out.bounds.x0; x <= out.bounds.x1; ++x) {
            if (!m[std::size_t(y) * w + x]) continue;
            const dvec2 d = dvec2(x, y) - apex;
            const double angle = glm::degrees(std::atan2(d.x, d.y)) - out.tiltDegrees + out.sector.halfAngleDegrees;
            const int b = int(std::floor(angle));
            if (b < 0 || b >= bins) continue;
            const double r = glm::length(d * spacing);
            nearest[b] = std::min(nearest[b], r), farthest[b] = std::max(farthest[b], r);
        }
    const auto median = [](std::vector<double> v) {
        v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
        if (v.empty()) return 0.0;
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
        return v[v.size() / 2];
    };
    out.sector.nearMm = median(nearest);
    out.sector.farMm = median(farthest);
    out.region = std::move(m);
    return out;
}

}  // namespace phasecast::fusion
