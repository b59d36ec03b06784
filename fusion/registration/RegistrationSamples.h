// The two images an intensity-based registration compares, as samples: the moving image
// (ultrasound plane or volume) on a coarser grid for each resolution level (a level of a
// Gaussian pyramid, or block means), masked by its real support eroded at the border, and the
// reference MR (and its gradient magnitude, for LC²), smoothed to the same level, resliced at
// those samples' world points for a candidate pose with fusion's trilinear convention.
#pragma once

#include "fusion/SimulatedUltrasound.h"
#include "fusion/registration/SimilarityMetrics.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace phasecast::fusion {

// One frame of the moving modality on a grid coarsened by `factor` (each sample the mean of a
// factor^2 block of a plane, factor^3 of a volume), in the modality's own world.
struct MovingGrid {
    ivec3 dims{0, 0, 1};
    std::vector<dvec3> points;  // modality world, mm
    std::vector<double> values;
    std::vector<std::uint8_t> mask;  // 1 where the whole block lies in the scan sector
    double spacingMm = 1.0;          // the finest grid spacing after coarsening, in the modality world
    double smoothingMm = 0.0;        // the Gaussian sigma the level was smoothed with (0: none)
    dmat4 modalityFromGrid{1.0};     // sample (x, y, z) of this grid -> modality world (= points)
};

struct PyramidOptions {
    // false: each coarse sample is the mean of its factor^2 (factor^3) block, masked out when
    // the block straddles the sector's edge. true: the frame is smoothed within its support by
    // a Gaussian of sigma = 0.5 * factor samples and sampled every factor-th sample (the
    // pyramid level the MR is smoothed to as well).
    bool gaussian = false;
    // The support is eroded by this much (mm) at its border, after closing one-sample holes:
    // the sweep's edge, where the reconstruction fades and the zeros begin, is no anatomy.
    double supportErosionMm = 0.0;
};

// `modalityFromIndex` places voxel (i, j, k) of the frame in the modality world; `sector` has
// one entry per voxel (non-zero: part of the scan) or is empty (every voxel counts).
MovingGrid movingGrid(const VolumeSequence& images, std::size_t frame, const dmat4& modalityFromIndex,
                      const std::vector<std::uint8_t>& sector, int factor, const PyramidOptions& pyramid = {});

// The central-difference gradient magnitude of one frame, in physical value units per mm, as a
// one-frame Float32 sequence on the same grid (one-sided at the grid's faces).
VolumeSequence gradientMagnitude(const VolumeSequence& volume, std::size_t frame);

// One frame of the reference MR, ready to be resliced: its values and (for LC²) its gradient
// magnitude.
class FixedVolume {
public:
    FixedVolume(const VolumeSequence& mr, std::size_t frame, bool withGradient);
    // The metric's samples for the moving grid placed by referenceFromModality: US values and
    // mask from the grid, MR (NaN outside the MR) and gradient resliced at the mapped points,
    // from the MR smoothed as the grid was (grid.smoothingMm; each level built once and kept).
    void resample(const MovingGrid& grid, const dmat4& referenceFromModality, MetricSamples& out) const;
    std::pair<double, double> valueRange() const { return range_; }
    // The MR smoothed to sigmaMm (0: as read), one float per voxel in index order (x fastest):
    // what resample interpolates, for a device that reslices it itself (MindEvaluator).
    std::vector<float> smoothedValues(double sigmaMm) const;
    const VolumeSequence& volume() const { return mr_; }
    std::size_t frame() const { return frame_; }

private:
    // The MR (and gradient) at one smoothing, interleaved per voxel for one pass of look-ups.
    struct Level {
        double sigmaMm = 0.0;
        std::vector<float> channels;
    };
    const Level& level(double sigmaMm) const;

    const VolumeSequence& mr_;
    std::size_t frame_;
    bool withGradient_;
    dmat4 indexFromWorld_;
    mutable std::vector<std::unique_ptr<Level>> levels_;
    std::pair<double, double> range_;
};

}  // namespace phasecast::fusion
