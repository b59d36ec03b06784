// Rigid (optionally similarity) intensity-based registration of one ultrasound frame (a plane
// or a volume) to one frame of the reference MR: the pose that maximises NMI, LC² or MIND-SSC
// over the moving image's support (eroded at its border) where the MR is, found by NLopt's
// BOBYQA (Powell's derivative-free trust-region method with a quadratic model; the metrics have
// no cheap analytic gradient) within bounds around the start, coarse to fine over pyramid
// levels, from several starts at the coarsest level (the capture range), with a verdict.
//
// The API for a caller that registers frame after frame (live tracking): build one FixedVolume
// per MR frame and keep it (it caches its smoothed levels), then per frame call registerFrame
// with the last good result as the start; apply the result only when !result.verdict.poor().
#pragma once

#include "fusion/registration/RegistrationSamples.h"
#include "fusion/registration/RegistrationVerdict.h"

#include <optional>
#include <string>
#include <vector>

namespace phasecast::fusion {

class MindEvaluator;

enum class RegistrationMetric { Nmi, Lc2, Mind };
const char* registrationMetricName(RegistrationMetric metric);
std::optional<RegistrationMetric> registrationMetricFromName(const std::string& name);

struct IntensityRegistrationOptions {
    RegistrationMetric metric = RegistrationMetric::Nmi;
    bool similarity = false;           // also one isotropic scale (about the sector's centre)
    std::vector<int> levels{4, 2, 1};  // coarsening factors of the moving grid, coarse to fine
    PyramidOptions pyramid;            // block means or Gaussian levels; support erosion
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
    // The capture range: at the coarsest level, BOBYQA also runs from the start moved by
    // +-coarseStartMm along each axis and turned +-coarseStartDegrees about each (12 more
    // starts); the best coarse result goes on to the finer levels. 0: the start alone.
    double coarseStartMm = 0.0, coarseStartDegrees = 0.0;
    VerdictOptions verdict;
    // MIND only: every evaluation of every level (the coarsest too, instead of the CPU's
    // descriptor lattice, a CPU shortcut) and the metric before and after go to this device
    // (render/RegistrationMetricPass); null: the CPU. Not owned.
    MindEvaluator* evaluator = nullptr;
};

// The options measured best on the real MR-US pair (RESECT case 24, docs/PERFORMANCE.md) for an
// ultrasound of `spacingMm` against MR: Gaussian pyramid, eroded support, multi-start.
IntensityRegistrationOptions realUltrasoundOptions(RegistrationMetric metric, double spacingMm, bool volume);

struct IntensityRegistrationResult {
    dmat4 referenceFromModality{1.0};
    double metricBefore = 0.0, metricAfter = 0.0;  // at the finest level
    int evaluations = 0;
    double seconds = 0.0;     // wall time
    double cpuSeconds = 0.0;  // processor time of this process meanwhile (one thread: its own)
    // The change from the start, about the sector's centre: rotation angle and translation.
    double rotationDegrees = 0.0, translationMm = 0.0, scale = 1.0;
    double overlapAfter = 1.0;  // share of the support inside the MR at the result
    RegistrationVerdict verdict;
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

// Whether the metric needs the MR's gradient magnitude (for FixedVolume).
bool metricNeedsGradient(RegistrationMetric metric);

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
