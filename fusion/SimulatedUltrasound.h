// Simulated 2D ultrasound with ground truth: a plane cut from a volume sequence (or from any
// field of world position and phase) at a known pose, by trilinear interpolation in physical
// units, turned into echo brightness by an EchoModel (blood dark, tissue bright), with seeded
// multiplicative speckle and a scan sector (fan). Pixels outside the fan, and fan pixels beyond
// a source volume's grid (no tissue there), are exactly 0; the others are at least 1, so that the
// renderer's non-zero sector rule finds the scanned region and leaves the rest transparent. The result is a 2D+t VolumeSequence whose geometry places every pixel on the plane.
#pragma once

#include "fusion/EchoModel.h"
#include "fusion/VolumeSequence.h"

#include <cstdint>
#include <functional>

namespace phasecast::fusion {

// Where a simulated image lies: pixel (i, j) is at origin + i * pixelSizeMm.x * uAxis +
// j * pixelSizeMm.y * vAxis in the world. Row j grows away from the probe (image "down").
struct PlanePose {
    dvec3 origin{0.0};         // world position of the centre of pixel (0, 0), mm
    dvec3 uAxis{1.0, 0.0, 0.0};  // unit, along image columns (i)
    dvec3 vAxis{0.0, 1.0, 0.0};  // unit, along image rows (j), orthogonal to uAxis
    dvec2 pixelSizeMm{0.5, 0.5};
    ivec2 size{256, 256};      // width x height in pixels

    dvec3 normal() const { return glm::normalize(glm::cross(uAxis, vAxis)); }
    // (i, j, k) -> world, k along the normal in units of one pixel width.
    dmat4 worldFromPixel() const;
    dvec3 pixelCentre(int i, int j) const;
    // The pose moved by a world offset in mm / by `mm` along its normal.
    PlanePose translated(const dvec3& offsetMm) const;
    PlanePose shiftedAlongNormal(double mm) const { return translated(normal() * mm); }
    // Throws std::invalid_argument unless the axes are unit, orthogonal and the sizes positive.
    void validate() const;
};

// A fan: rays from the apex (the probe face centre) at the middle of the top edge, within
// +-halfAngle of the image's v direction, between nearMm and farMm from the apex.
struct Sector {
    bool enabled = true;
    double halfAngleDegrees = 40.0;
    double nearMm = 0.0;
    double farMm = 1e9;  // clipped by the image anyway
    // The fan's axis from the image's downward direction, towards +u (the fan's two edges are at
    // tilt - halfAngle and tilt + halfAngle): a probe image need not be symmetric.
    double tiltDegrees = 0.0;
    // Apex in pixel coordinates; x < 0 means the middle of the top edge.
    dvec2 apexPixel{-1.0, 0.0};

    bool contains(const PlanePose& pose, double i, double j) const;
};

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
