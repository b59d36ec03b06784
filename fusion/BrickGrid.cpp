#include "fusion/BrickGrid.h"

#include "fusion/VolumeTexels.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace phasecast::fusion {

namespace {

// The texel values (what the GPU's normalized texture reads) of one voxel row, read as stored.
template <typename T> void texelRow(const std::byte* p, std::size_t n, ScalarType type, float* out) {
    for (std::size_t x = 0; x < n; ++x) {
        T raw;
        std::memcpy(&raw, p + x * sizeof(T), sizeof(T));
        out[x] = float(texelFromRaw(type, double(raw)));
    }
}

void texelRow(const VolumeSequence& s, std::size_t frame, std::size_t first, std::size_t n, float* out) {
    const std::byte* p = s.frames[frame]->data() + first * bytesPerScalar(s.scalarType);
    switch (s.scalarType) {
    case ScalarType::UInt8: texelRow<std::uint8_t>(p, n, s.scalarType, out); break;
    case ScalarType::Int8: texelRow<std::int8_t>(p, n, s.scalarType, out); break;
    case ScalarType::UInt16: texelRow<std::uint16_t>(p, n, s.scalarType, out); break;
    case ScalarType::Int16: texelRow<std::int16_t>(p, n, s.scalarType, out); break;
    case ScalarType::Float32: texelRow<float>(p, n, s.scalarType, out); break;
    }
}

// Min/max of one frame per brick, apron included: a sample at texture coordinate x reads
// voxels floor(x*n - 0.5) and the next, so brick b (voxels [bB, bB+B)) can touch b*B-1 .. b*B+B.
// Each voxel row is first reduced to its bricks along x (apron included), then those few
// values go into every (y, z) brick whose apron covers the row: the same minima and maxima as
// spreading every voxel, with about a tenth of the updates (a 256^3 frame is uploaded while
// the next one inflates).
void frameBounds(const VolumeSequence& s, std::size_t frame, ivec3 bricks, ivec3 shape, std::vector<float>& lo,
                 std::vector<float>& hi) {
    const ivec3 d = s.geometry.dims;
    lo.assign(std::size_t(bricks.x) * bricks.y * bricks.z, 1e30f);
    hi.assign(lo.size(), -1e30f);
    std::vector<float> row(std::size_t(d.x)), rowLo(std::size_t(bricks.x)), rowHi(std::size_t(bricks.x));
    // Bricks along an axis whose range [b*B - 1, b*B + B] holds coordinate c.
    const auto span = [](int c, int n, int B) {
        const int a = c - B;
        return std::pair{a <= 0 ? 0 : (a + B - 1) / B, std::min(n - 1, (c + 1) / B)};
    };
    for (int z = 0; z < d.z; ++z)
        for (int y = 0; y < d.y; ++y) {
            texelRow(s, frame, (std::size_t(z) * d.y + y) * d.x, std::size_t(d.x), row.data());
            for (int bx = 0; bx < bricks.x; ++bx) {
                const int x0 = std::max(0, bx * shape.x - 1), x1 = std::min(d.x - 1, bx * shape.x + shape.x);
                const auto [mn, mx] = std::minmax_element(row.begin() + x0, row.begin() + x1 + 1);
                rowLo[std::size_t(bx)] = *mn;
                rowHi[std::size_t(bx)] = *mx;
            }
            const auto [bz0, bz1] = span(z, bricks.z, shape.z);
            const auto [by0, by1] = span(y, bricks.y, shape.y);
            for (int bz = bz0; bz <= bz1; ++bz)
                for (int by = by0; by <= by1; ++by) {
                    const std::size_t base = (std::size_t(bz) * bricks.y + by) * bricks.x;
                    for (int bx = 0; bx < bricks.x; ++bx) {
                        lo[base + bx] = std::min(lo[base + bx], rowLo[std::size_t(bx)]);
                        hi[base + bx] = std::max(hi[base + bx], rowHi[std::size_t(bx)]);
                    }
                }
        }
}

}  // namespace

ivec3 BrickGrid::brickShape(const VolumeGeometry& g) {
    ivec3 shape;
    for (int a = 0; a < 3; ++a) shape[a] = std::clamp(int(std::lround(TargetMm / g.spacing[a])), 1, MaxVoxels);
    return shape;
}

BrickGrid BrickGrid::shaped(const VolumeSequence& s) {
    if (s.components != 1) throw std::invalid_argument("BrickGrid: scalar volumes only");
    BrickGrid g;
    const ivec3 d = s.geometry.dims;
    g.shape_ = brickShape(s.geometry);
    g.bricks_ = (d + g.shape_ - ivec3(1)) / g.shape_;
    g.lo_.resize(s.frameCount());
    g.hi_.resize(s.frameCount());
    return g;
}

void BrickGrid::addFrame(const VolumeSequence& s, std::size_t f) { frameBounds(s, f, bricks_, shape_, lo_.at(f), hi_.at(f)); }

std::size_t BrickGrid::framesWithBounds() const {
    std::size_t n = 0;
    for (std::size_t f = 0; f < lo_.size(); ++f) n += hasFrame(f) ? 1 : 0;
    return n;
}

BrickGrid BrickGrid::build(const VolumeSequence& s) {
    BrickGrid g = shaped(s);
    std::atomic<std::size_t> next{0};
    const unsigned workers = std::max(1u, std::min(std::thread::hardware_concurrency(), unsigned(s.frameCount())));
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w)
        pool.emplace_back([&] {
            for (std::size_t f = next++; f < s.frameCount(); f = next++) frameBounds(s, f, g.bricks_, g.shape_, g.lo_[f], g.hi_[f]);
        });
    for (auto& t : pool) t.join();
    return g;
}

std::vector<std::uint8_t> BrickGrid::occupancy(dvec2 tfFromTexel, const std::vector<glm::vec4>& table) const {
    // Prefix counts of non-zero opacity entries: a brick is occupied when any entry between the
    // ones bracketing its transfer-coordinate range is non-zero (linear interpolation between
    // two zero entries is zero).
    const int n = int(table.size());
    std::vector<int> prefix(std::size_t(n) + 1, 0);
    for (int i = 0; i < n; ++i) prefix[std::size_t(i) + 1] = prefix[std::size_t(i)] + (table[std::size_t(i)].a > 0.0f ? 1 : 0);
    const auto entry = [&](double texel) { return std::clamp(texel * tfFromTexel.x + tfFromTexel.y, 0.0, 1.0) * (n - 1); };
    std::vector<std::uint8_t> occ(bricksPerFrame() * frameCount(), 0);
    for (std::size_t f = 0; f < frameCount(); ++f) {
        if (!hasFrame(f)) {  // not arrived yet: never drawn from, and never wrongly skipped
            std::fill_n(occ.begin() + std::ptrdiff_t(f * bricksPerFrame()), bricksPerFrame(), std::uint8_t(255));
            continue;
        }
        for (std::size_t b = 0; b < bricksPerFrame(); ++b) {
            if (lo_[f][b] > hi_[f][b]) continue;  // no voxel (cannot happen for a full grid)
            double u0 = entry(lo_[f][b]), u1 = entry(hi_[f][b]);
            if (u0 > u1) std::swap(u0, u1);
            const int i0 = std::max(0, int(std::floor(u0))), i1 = std::min(n - 1, int(std::ceil(u1)));
            occ[f * bricksPerFrame() + b] = prefix[std::size_t(i1) + 1] - prefix[std::size_t(i0)] > 0 ? 255 : 0;
        }
    }
    return occ;
}

}  // namespace phasecast::fusion
