// Simulated 2D ultrasound with ground truth: a plane cut from a volume sequence (or from any
// field of world position and phase) at a known pose, by trilinear interpolation in physical
// units, turned into echo brightness by an EchoModel (blood dark, tissue bright), with seeded
// multiplicative speckle and a scan sector (fan). Pixels outside the fan, and fan pixels beyond
// a source volume's grid (no tissue there), are exactly 0; the others are at least 1, so that the
// renderer's non-zero sector rule finds the scanned region and leaves the rest transparent. The result is a 2D+t VolumeSequence whose geometry places every pixel on the plane.
#pragma once

#include "fusion/EchoModel.h"
#include "fusion/PlanePose.h"
#include "fusion/Sector.h"
#include "fusion/VolumeSequence.h"

#include <cstdint>
#include <functional>

namespace phasecast::fusion {

struct SpeckleOptions {
    bool enabled = true;
    std::uint32_t seed = 1;
    double correlationMm = 0.6;  // spatial size of a speckle grain (box filter width)
};

struct UltrasoundSimulation {
    PlanePose pose;
    Sector sector;
    SpeckleOptions speckle;
    // The source window [lo, hi] normalized to [0,1] for the echo model, whose brightness maps
    // onto 1..255 inside the fan. lo >= hi means: the 1st to the 99.5th percentile of the source
    // (simulationWindow()).
    double valueLo = 0.0, valueHi = 0.0;
    EchoModel echo;
};

// The source window a simulation uses (valueLo, valueHi if given, else from the histogram).
std::pair<double, double> simulationWindow(const VolumeSequence& source, const UltrasoundSimulation& sim);
// The echo brightness in [0,1] that a source value becomes, before speckle: the ground truth a
// simulated pixel is compared with.
double echoTruth(const UltrasoundSimulation& sim, double lo, double hi, double value);

// Physical values of a sequence's frames at world points, trilinear; points further than half a
// voxel outside the grid read as `outside`. Holds a reference to the sequence.
class TrilinearSampler {
public:
    explicit TrilinearSampler(const VolumeSequence& sequence);
    double operator()(std::size_t frame, const dvec3& world, double outside) const;

private:
    const VolumeSequence& sequence_;
    dmat4 indexFromWorld_;
};

// One 2D frame per source frame (same phases, frame time and ED/ES), UInt8, dims.z == 1.
VolumeSequence simulatePlane(const VolumeSequence& source, const UltrasoundSimulation& sim);

// One 2D frame per phase in `phases`, sampling field(world, phase); the value range must be
// given in sim (valueLo < valueHi).
using IntensityField = std::function<double(const dvec3& world, double phase)>;
VolumeSequence simulatePlane(const IntensityField& field, const std::vector<double>& phases,
                             const UltrasoundSimulation& sim);

// The geometry that places pixel (i, j, 0) of a plane at pose.pixelCentre(i, j); the third axis
// is the normal with spacing `thicknessMm`.
VolumeGeometry planeGeometry(const PlanePose& pose, double thicknessMm = 1.0);

// Pearson correlation of two equally long sample lists (0 when either is constant).
double normalizedCorrelation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace phasecast::fusion
