// Simulated ultrasound of the built-in beating-heart phantom, with ground truth: the standard
// cardiac views (apical four-chamber, mid short-axis) as 2D plane sequences cut from the
// analytic phantom at known poses, and a 3D ultrasound sequence on its own coarser grid and
// frame count, in a probe frame that moves with a known rigid offset per phase.
#pragma once

#include "fusion/Registration.h"
#include "fusion/Scene.h"
#include "fusion/SimulatedUltrasound.h"

#include <string>

namespace phasecast::fusion {

// The phantom's left ventricle (fusion/Phantom.cpp): centre and the unit long axis pointing from
// the base to the apex (left, anterior, inferior in LPS), and the end-diastolic outer half-length.
struct PhantomHeartGeometry {
    dvec3 lvCentre;
    dvec3 rvCentre;
    dvec3 baseToApex;
    double lvHalfLengthMm;
};
PhantomHeartGeometry phantomHeartGeometry();

struct CardiacView {
    std::string name;  // "apical-4-chamber", "short-axis"
    PlanePose pose;
    Sector sector;
};

// Probe at the apex looking towards the base, the plane through both ventricles.
CardiacView phantomApicalFourChamber(double pixelSizeMm = 0.6, int sizePixels = 224);
// Plane across the long axis through the LV centre, probe anterior (parasternal).
CardiacView phantomShortAxis(double pixelSizeMm = 0.6, int sizePixels = 224);

// A view of the phantom as a 2D+t sequence of `frames` evenly spaced phases.
VolumeSequence simulatePhantomView(const CardiacView& view, int frames, const SpeckleOptions& speckle);

struct PhantomVolumeOptions {
    int frames = 13;
    int size = 40;            // voxels per axis
    double spacingMm = 3.0;   // coarser than the default MR phantom's 2.5 mm
    double coneHalfAngleDegrees = 38.0;
    SpeckleOptions speckle{true, 11, 0.0};
    EchoModel echo;  // phantom intensity -> echo brightness, as the planes
};

// The known motion of the 3D probe: referenceFromModality at phase phi, a few mm and degrees,
// cyclic over the beat.
dmat4 phantomProbeMotion(double phi);

struct SimulatedUltrasoundVolume {
    VolumeSequence sequence;    // UInt8, 0 outside the cone, >= 1 inside; in the probe's world
    Registration registration;  // referenceFromModality keyed at the frame phases
};

// Frame k at phase phi_k samples the phantom at phantomProbeMotion(phi_k) * x for each voxel x,
// so that registration moves it onto the MR.
SimulatedUltrasoundVolume simulatePhantomVolume(const PhantomVolumeOptions& options = {});

// The demo's display settings for its simulated modalities (shared by `phasecast phantom`
// and the benchmark's fused scene): a plane sequence with window/level over its 1..255 echo
// values, and the 3D ultrasound with the ultrasound preset and its per-phase registration.
PlaneLayer phantomPlaneLayer(const std::string& name, VolumeSequence images);
VolumeLayer phantomUltrasoundLayer(SimulatedUltrasoundVolume us, double spacingMm);

}  // namespace phasecast::fusion
