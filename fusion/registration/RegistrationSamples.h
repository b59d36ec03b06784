// The two images an intensity-based registration compares, as samples: the moving image
// (ultrasound plane or volume) block-averaged onto a coarser grid for each resolution level,
// and the reference MR (and its gradient magnitude, for LC²) resliced at those samples' world
// points for a candidate pose, through fusion's one trilinear sampler.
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
};

// `modalityFromIndex` places voxel (i, j, k) of the frame in the modality world; `sector` has
// one entry per voxel (non-zero: part of the scan) or is empty (every voxel counts).
MovingGrid movingGrid(const VolumeSequence& images, std::size_t frame, const dmat4& modalityFromIndex,
                      const std::vector<std::uint8_t>& sector, int factor);

// The central-difference gradient magnitude of one frame, in physical value units per mm, as a
// one-frame Float32 sequence on the same grid (one-sided at the grid's faces).
VolumeSequence gradientMagnitude(const VolumeSequence& volume, std::size_t frame);

// One frame of the reference MR, ready to be resliced: its values and (for LC²) its gradient
// magnitude.
class FixedVolume {
public:
    FixedVolume(const VolumeSequence& mr, std::size_t frame, bool withGradient);
    // The metric's samples for the moving grid placed by referenceFromModality: US values and
    // mask from the grid, MR (NaN outside the MR) and gradient resliced at the mapped points.
    void resample(const MovingGrid& grid, const dmat4& referenceFromModality, MetricSamples& out) const;
    std::pair<double, double> valueRange() const { return range_; }

private:
    const VolumeSequence& mr_;
    std::size_t frame_;
    std::unique_ptr<VolumeSequence> gradient_;
    TrilinearSampler sampleMr_;
    std::unique_ptr<TrilinearSampler> sampleGradient_;
    std::pair<double, double> range_;
};

}  // namespace phasecast::fusion
