// Trials on a real MR-US pair whose tracked alignment is known (RESECT case 24: MR and 3D
// ultrasound on one grid, aligned by tracking to about 1 mm; the tracked pose is the identity).
// Shared by `phasecast register-bench --resect` (docs/PERFORMANCE.md) and the CI test: the
// ultrasound volume as a moving frame over its real support, the RMS distance of two poses over
// that support, and 2D planes resliced from the ultrasound at random poses through its sweep
// (real ultrasound contrast with a known answer, for the 2D path).
#pragma once

#include "fusion/registration/IntensityRegistration.h"

#include <cstdint>
#include <vector>

namespace phasecast::fusion {

// The 3D ultrasound as a moving frame: voxel -> world from its geometry, support = non-zero.
MovingFrame ultrasoundVolumeFrame(const VolumeSequence& us);

// World points of the frame's support voxels (every `stride`-th one in each axis) and their
// centroid.
std::vector<dvec3> supportPoints(const MovingFrame& frame, int stride);
dvec3 centroid(const std::vector<dvec3>& points);

// One plane resliced (trilinear) from a volume, with its support (pixels inside the volume's
// non-zero support), at its true pose: pixel -> world is `images.geometry.worldFromIndex()`.
struct ReslicedPlane {
    VolumeSequence images;
    MovingFrame frame;  // points into `images`: do not copy a ReslicedPlane
    dvec3 centre{0.0};
    double supportShare = 0.0;
};

// A plane sizeMm across at pixelMm through a random support voxel of `us` near its centroid,
// with a uniformly random orientation (seeded); planes whose support covers less than
// minShare of the pixels are redrawn (up to 100 times).
void reslicePlane(const VolumeSequence& us, std::uint32_t seed, double sizeMm, double pixelMm, double minShare,
                  ReslicedPlane& out);

}  // namespace phasecast::fusion
