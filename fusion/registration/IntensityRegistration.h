// Rigid (optionally similarity) intensity-based registration of one ultrasound frame (a plane
// or a volume) to one frame of the reference MR: the pose that maximises NMI or LC² over the
// masked overlap, found by NLopt's BOBYQA (Powell's derivative-free trust-region method with a
// quadratic model; the metrics have no cheap analytic gradient) within bounds around the start,
// coarse to fine over block-averaged grids.
#pragma once

#include "fusion/registration/RegistrationSamples.h"

#include <string>
#include <vector>

namespace phasecast::fusion {

enum class RegistrationMetric { Nmi, Lc2 };
const char* registrationMetricName(RegistrationMetric metric);

struct IntensityRegistrationOptions {
    RegistrationMetric metric = RegistrationMetric::Nmi;
    bool similarity = false;           // also one isotropic scale (about the sector's centre)
    std::vector<int> levels{4, 2, 1};  // coarsening factors of the moving grid, coarse to fine
    // Bounds of the search about the start: translation in mm, rotation in degrees (each
    // component of the rotation vector), scale +-maxScaleChange.
    double searchMm = 20.0, searchDegrees = 20.0, maxScaleChange = 0.2;
    int bins = 16;               // NMI histogram bins per image (16 beat 32 and 64 under speckle)
    double lc2PatchMm = 9.0;     // LC² patch width (at least 3 samples at every level)
    int evaluationsPerLevel = 400;
    double toleranceMm = 0.005;  // stop when a step changes every parameter less (mm, degrees)
    // Poses that keep less than this share of the sector's overlap with the MR at the start
    // score 0 (the metric alone would reward sliding off the MR onto a few lucky samples).
    double minimumOverlap = 0.5;
};

struct IntensityRegistrationResult {
    dmat4 referenceFromModality{1.0};
    double metricBefore = 0.0, metricAfter = 0.0;  // at the finest level
    int evaluations = 0;
    double seconds = 0.0;
    // The change from the start, about the sector's centre: rotation angle and translation.
    double rotationDegrees = 0.0, translationMm = 0.0, scale = 1.0;
};

// The moving frame: its images, the frame, voxel -> modality world, and the scan sector (one
// entry per voxel, empty = all).
struct MovingFrame {
    const VolumeSequence* images = nullptr;
    std::size_t frame = 0;
    dmat4 modalityFromIndex{1.0};
    std::vector<std::uint8_t> sector;
};

IntensityRegistrationResult registerFrame(const FixedVolume& fixed, const MovingFrame& moving, const dmat4& start,
                                          const IntensityRegistrationOptions& options = {});

// The metric of one pose at one coarsening factor (for tests and reports).
double metricAt(const FixedVolume& fixed, const MovingGrid& grid, const dmat4& referenceFromModality,
                const IntensityRegistrationOptions& options);

// How far apart two poses are over the points of a moving grid: the RMS distance of the points
// mapped by each (mm), and the angle of the relative rotation (degrees).
struct PoseDifference {
    double rmsMm = 0.0;
    double degrees = 0.0;
};
PoseDifference poseDifference(const dmat4& a, const dmat4& b, const std::vector<dvec3>& points);

}  // namespace phasecast::fusion
