#include "fusion/BrickGrid.h"

#include "fusion/VolumeTexels.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <thread>

namespace phasecast::fusion {

namespace {

// Running min/max that ignores NaN (a float frame's NaN never widens a range).
template <class T> struct Range {
    T lo = std::numeric_limits<T>::has_infinity ? std::numeric_limits<T>::infinity() : std::numeric_limits<T>::max();
    T hi = std::numeric_limits<T>::has_infinity ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::lowest();
    // std::min/max keep their first argument when the second is NaN.
    void add(T v) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    void add(const Range& r) {
        lo = std::min(lo, r.lo);
        hi = std::max(hi, r.hi);
    }
};

// Voxels [bB, bB + B] of brick b along an axis of n voxels, clamped to the grid.
inline int lastVoxel(int b, int B, int n) { return std::min(n - 1, b * B + B); }

// Per-brick min/max of one frame, one brick slab (along z) at a time: first the element-wise
// min/max over the rows [bB, bB + B] of each brick row of the slab's slices, a running range per
// voxel column kept in a small buffer (contiguous rows: the loop vectorizes, and every voxel is
// read straight from the frame's typed buffer about once), then along x over those columns per
// brick. Min and max are exact and order-free, so this equals any other order of reduction.
// The upload runs this per arriving frame on the thread beside the inflate (issue 10): it is
// most of that thread's work and must stay a small fraction of the inflate's.
template <class T>
void frameBounds(const T* v, ivec3 d, ivec3 bricks, ivec3 B, ScalarType type, std::vector<float>& lo,
                 std::vector<float>& hi) {
    const std::size_t nx = std::size_t(d.x), bx = std::size_t(bricks.x), by = std::size_t(bricks.y);
    const Range<T> none;
    std::vector<T> columnLo(by * nx), columnHi(by * nx);  // [by][x] over the current slab
    lo.assign(std::size_t(bricks.z) * by * bx, 0.0f);
    hi.assign(lo.size(), 0.0f);
    for (int bz = 0; bz < bricks.z; ++bz) {
        std::fill(columnLo.begin(), columnLo.end(), none.lo);
        std::fill(columnHi.begin(), columnHi.end(), none.hi);
        for (int z = bz * B.z, ez = lastVoxel(bz, B.z, d.z); z <= ez; ++z)
            for (int b = 0; b < bricks.y; ++b) {
                T* __restrict l = &columnLo[std::size_t(b) * nx];
                T* __restrict h = &columnHi[std::size_t(b) * nx];
                for (int y = b * B.y, ey = lastVoxel(b, B.y, d.y); y <= ey; ++y) {
                    const T* __restrict row = v + (std::size_t(z) * std::size_t(d.y) + std::size_t(y)) * nx;
                    // std::min/max keep their first argument when the second is NaN.
                    for (std::size_t x = 0; x < nx; ++x) {
                        l[x] = std::min(l[x], row[x]);
                        h[x] = std::max(h[x], row[x]);
                    }
                }
            }
        for (std::size_t b = 0; b < by; ++b)
            for (int c = 0; c < bricks.x; ++c) {
                Range<T> r;
                for (int x = c * B.x, ex = lastVoxel(c, B.x, d.x); x <= ex; ++x)
                    r.add(Range<T>{columnLo[b * nx + std::size_t(x)], columnHi[b * nx + std::size_t(x)]});
                const std::size_t k = (std::size_t(bz) * by + b) * bx + std::size_t(c);
                // Texels are a monotone function of the raw value: the raw range's ends bound them.
                lo[k] = r.lo > r.hi ? 1.0f : float(texelFromRaw(type, double(r.lo)));
                hi[k] = r.lo > r.hi ? -1.0f : float(texelFromRaw(type, double(r.hi)));
            }
    }
}

void frameBounds(const VolumeSequence& s, std::size_t frame, ivec3 bricks, ivec3 shape, std::vector<float>& lo,
                 std::vector<float>& hi) {
    const std::byte* p = s.frames[frame]->data();
    const ivec3 d = s.geometry.dims;
    // Frame buffers come from std::vector<std::byte> (operator new alignment): typed reads are aligned.
    switch (s.scalarType) {
    case ScalarType::UInt8: return frameBounds(reinterpret_cast<const std::uint8_t*>(p), d, bricks, shape, s.scalarType, lo, hi);
    case ScalarType::Int8: return frameBounds(reinterpret_cast<const std::int8_t*>(p), d, bricks, shape, s.scalarType, lo, hi);
    case ScalarType::UInt16: return frameBounds(reinterpret_cast<const std::uint16_t*>(p), d, bricks, shape, s.scalarType, lo, hi);
    case ScalarType::Int16: return frameBounds(reinterpret_cast<const std::int16_t*>(p), d, bricks, shape, s.scalarType, lo, hi);
    case ScalarType::Float32: return frameBounds(reinterpret_cast<const float*>(p), d, bricks, shape, s.scalarType, lo, hi);
    }
}

}  // namespace

ivec3 BrickGrid::brickShape(const VolumeGeometry& g) {
    ivec3 shape;
    for (int a = 0; a < 3; ++a) shape[a] = std::clamp(int(std::lround(TargetMm / g.spacing[a])), 1, MaxVoxels);
    return shape;
}

ivec3 BrickGrid::brickCount(const VolumeGeometry& g) {
    const ivec3 shape = brickShape(g);
    ivec3 n;
    for (int a = 0; a < 3; ++a) n[a] = std::max(1, (g.dims[a] - 1 + shape[a] - 1) / shape[a]);
    return n;
}

BrickGrid BrickGrid::shaped(const VolumeSequence& s) {
    if (s.components != 1) throw std::invalid_argument("BrickGrid: scalar volumes only");
    BrickGrid g;
    g.dims_ = s.geometry.dims;
    g.shape_ = brickShape(s.geometry);
    g.bricks_ = brickCount(s.geometry);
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

namespace {
// Prefix counts of non-zero opacity entries: a brick is occupied when any entry between the ones
// bracketing its transfer-coordinate range is non-zero (linear interpolation between two zero
// entries is zero).
std::vector<int> opaquePrefix(const std::vector<glm::vec4>& table) {
    std::vector<int> prefix(table.size() + 1, 0);
    for (std::size_t i = 0; i < table.size(); ++i) prefix[i + 1] = prefix[i] + (table[i].a > 0.0f ? 1 : 0);
    return prefix;
}
}  // namespace

std::vector<std::uint8_t> BrickGrid::occupancy(dvec2 tfFromTexel, const std::vector<glm::vec4>& table) const {
    std::vector<std::uint8_t> occ;
    occ.reserve(bricksPerFrame() * frameCount());
    for (std::size_t f = 0; f < frameCount(); ++f) {
        const std::vector<std::uint8_t> one = frameOccupancy(tfFromTexel, table, f);
        occ.insert(occ.end(), one.begin(), one.end());
    }
    return occ;
}

std::vector<std::uint8_t> BrickGrid::frameOccupancy(dvec2 tfFromTexel, const std::vector<glm::vec4>& table, std::size_t f) const {
    // Not arrived yet: never drawn from, and never wrongly skipped.
    if (!hasFrame(f)) return std::vector<std::uint8_t>(bricksPerFrame(), 255);
    const std::vector<int> prefix = opaquePrefix(table);
    const int n = int(table.size());
    const auto entry = [&](double texel) { return std::clamp(texel * tfFromTexel.x + tfFromTexel.y, 0.0, 1.0) * (n - 1); };
    std::vector<std::uint8_t> occ(bricksPerFrame(), 0);
    for (std::size_t b = 0; b < bricksPerFrame(); ++b) {
        if (lo_[f][b] > hi_[f][b]) continue;  // only NaN voxels
        double u0 = entry(lo_[f][b]), u1 = entry(hi_[f][b]);
        if (u0 > u1) std::swap(u0, u1);
        const int i0 = std::max(0, int(std::floor(u0))), i1 = std::min(n - 1, int(std::ceil(u1)));
        occ[b] = prefix[std::size_t(i1) + 1] - prefix[std::size_t(i0)] > 0 ? 255 : 0;
    }
    return occ;
}

std::vector<BrickGrid::BrickBox> BrickGrid::occupiedBoxes(const std::vector<std::uint8_t>& occupancy) const {
    if (occupancy.size() != bricksPerFrame() * frameCount()) throw std::invalid_argument("BrickGrid: occupancy of another grid");
    std::vector<BrickBox> boxes(frameCount());
    for (std::size_t f = 0; f < frameCount(); ++f) boxes[f] = occupiedBox(occupancy.data() + f * bricksPerFrame());
    return boxes;
}

BrickGrid::BrickBox BrickGrid::occupiedBox(const std::uint8_t* occupancy) const {
    BrickBox box;
    for (int z = 0; z < bricks_.z; ++z)
        for (int y = 0; y < bricks_.y; ++y)
            for (int x = 0; x < bricks_.x; ++x) {
                if (!occupancy[(std::size_t(z) * bricks_.y + y) * bricks_.x + x]) continue;
                const ivec3 at{x, y, z};
                const bool first = box.empty();
                box.lo = first ? at : glm::min(box.lo, at);
                box.hi = first ? at : glm::max(box.hi, at);
            }
    return box;
}

std::pair<dvec3, dvec3> BrickGrid::textureBox(const BrickBox& box) const {
    dvec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
        // Brick b starts at voxel centre bB: texture coordinate (bB + 0.5) / dims.
        const double n = dims_[a], B = shape_[a];
        lo[a] = box.lo[a] == 0 ? 0.0 : (box.lo[a] * B + 0.5) / n;
        hi[a] = box.hi[a] == bricks_[a] - 1 ? 1.0 : ((box.hi[a] + 1) * B + 0.5) / n;
    }
    return {lo, hi};
}

}  // namespace phasecast::fusion
