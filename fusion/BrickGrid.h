// Empty-space skipping, the scene side: per frame of a volume sequence, the minimum and maximum
// texel value (what the GPU's normalized texture reads) of each brick, so that every trilinear
// sample whose texture coordinate lies in the brick is bounded by them. Bricks lie on the grid
// of voxel centres: brick b along an axis of B voxels a brick spans voxel indices [bB, bB + B],
// which are exactly the voxels a trilinear sample between those centres reads (no apron; the
// first and last bricks also own the half voxel to the texture's edge, where clamping reads
// the edge voxel). Built once per sequence (at upload) from the frames' typed buffers, on
// worker threads; for a sequence still arriving, frame by frame as each comes (shaped(),
// addFrame()) on the uploading thread, beside the inflate. A brick's occupancy under a transfer function (does any texel value in its
// range classify with non-zero opacity?) is recomputed only when the transfer function, the
// layer opacity or the step changes, never per frame. Plain data: the GPU scene uploads the
// occupancy as a texture, and the march leaps over empty bricks.
#pragma once

#include "fusion/VolumeSequence.h"

#include <cstdint>
#include <vector>

namespace phasecast::fusion {

class BrickGrid {
public:
    // Bricks about this many mm on a side, at most MaxVoxels and at least one voxel along each
    // axis: a stack of 10 mm slices (cine MR) gets one slice interval per brick, not eight.
    static constexpr double TargetMm = 8.0;
    static constexpr int MaxVoxels = 8;
    static ivec3 brickShape(const VolumeGeometry& geometry);
    // Bricks along each axis: ceil((dims - 1) / shape), at least one.
    static ivec3 brickCount(const VolumeGeometry& geometry);

    BrickGrid() = default;
    // Scalar sequences only (colour volumes are not marched).
    static BrickGrid build(const VolumeSequence& sequence);
    // The grid of a sequence still arriving: no frame's bounds yet; addFrame(k) as frame k comes.
    // occupancy() counts every brick of a frame without bounds as occupied.
    static BrickGrid shaped(const VolumeSequence& sequence);
    void addFrame(const VolumeSequence& sequence, std::size_t frame);
    bool hasFrame(std::size_t frame) const { return frame < lo_.size() && !lo_[frame].empty(); }
    std::size_t framesWithBounds() const;

    ivec3 bricks() const { return bricks_; }
    ivec3 brickVoxels() const { return shape_; }
    std::size_t frameCount() const { return lo_.size(); }
    std::size_t bricksPerFrame() const { return std::size_t(bricks_.x) * bricks_.y * bricks_.z; }
    float lo(std::size_t frame, std::size_t brick) const { return lo_[frame][brick]; }
    float hi(std::size_t frame, std::size_t brick) const { return hi_[frame][brick]; }

    // Occupancy of every brick of every frame, frames stacked along z (frame f's brick (x,y,z)
    // at z + f * bricks().z): 255 where some texel value in the brick's range maps, through
    // transfer coordinate u = texel * tfFromTexel.x + tfFromTexel.y, to a non-zero opacity of
    // `marchTable` (TransferFunction::marchTable, linearly interpolated as the march reads it).
    std::vector<std::uint8_t> occupancy(dvec2 tfFromTexel, const std::vector<glm::vec4>& marchTable) const;
    // The same for one frame alone (bricksPerFrame() entries): a frame that has just arrived,
    // added to the others' without recomputing them.
    std::vector<std::uint8_t> frameOccupancy(dvec2 tfFromTexel, const std::vector<glm::vec4>& marchTable, std::size_t frame) const;

    // The occupied bricks of each frame (of an `occupancy()` result) as one box of brick indices,
    // inclusive; empty where no brick of the frame is occupied.
    struct BrickBox {
        ivec3 lo{1, 1, 1}, hi{0, 0, 0};
        bool empty() const { return lo.x > hi.x; }
    };
    std::vector<BrickBox> occupiedBoxes(const std::vector<std::uint8_t>& occupancy) const;
    // The box of one frame's occupancy (bricksPerFrame() entries from `frameOccupancy`).
    BrickBox occupiedBox(const std::uint8_t* frameOccupancy) const;
    // The texture coordinates a non-empty box covers: the first and last bricks along an axis
    // reach the texture's edges.
    std::pair<dvec3, dvec3> textureBox(const BrickBox& box) const;

private:
    ivec3 dims_{0, 0, 0};
    ivec3 bricks_{0, 0, 0};
    ivec3 shape_{MaxVoxels, MaxVoxels, MaxVoxels};
    std::vector<std::vector<float>> lo_, hi_;  // [frame][brick]
};

}  // namespace phasecast::fusion
