// What phasecast shows before the user chooses: the scene for one volume sequence opened on its
// own (the cardiac MR transfer function, or the ultrasound one for a 3D ultrasound, over the
// data's histogram window, presetForData, and the default camera; a single image in a slice view), and the default camera of any scene that brings none: along the
// reference modality's slice axis as its images were acquired, else from the patient's anterior.
#pragma once

#include "fusion/Scene.h"

#include <memory>
#include <optional>
#include <string>

namespace phasecast::fusion {

// A single image over time (dims.z 1) opens in an `acquired` slice view; a cine short-axis stack
// is cut open at its middle slice (acquiredSliceCut), its cardiac-MR window taken from the central
// half of its slices.
Scene sceneForVolume(std::shared_ptr<const VolumeSequence> sequence, const std::string& name = "MR",
                     const std::string& source = {});

// The clip plane that opens a cine short-axis stack (more than 3 slices 6 mm or more apart and at
// least 3 times their pixel size, as ACDC's; not a single image) at its middle slice (the lower of the two middle ones of an even count), across the view of `camera`,
// keeping the far side: a 3D view along the slice axis starts at the mid-ventricular short axis
// of a cine stack instead of its first slices. None for other grids.
std::optional<ClipPlane> acquiredSliceCut(const VolumeSequence& sequence, const Camera& camera);

// The transfer-function preset a volume opened alone gets: "ultrasound" for a 3D volume with
// padding (paddingValue: the outside of a 3D ultrasound sector, which MR has none of), else
// "cardiac-mr", whose red would paint an ultrasound as if it were tissue (issue 22).
const char* defaultPreset(const VolumeSequence& sequence);

// The index axis a grid's images were acquired across, where the grid reads best seen along it:
// the normal of a single image (the one axis with one voxel, the others with more: a 2D image
// sequence), else a slice axis coarser than 1.5 times the finest spacing (a stack of thick
// slices, a cine's short-axis stack). None for a near-isotropic volume.
std::optional<int> sliceAxis(const VolumeGeometry& geometry);

// The camera of a scene that brings none, fitted to every layer (Scene::worldBounds, of the
// volumes' voxels that carry signal: a sparse 3D ultrasound is framed on its sector): where the
// reference modality (Scene::referenceSequence) has a slice axis, looking along it at its first
// frame (a tracked plane's first pose) with image rows down and columns right, as acquired;
// otherwise from the anterior.
Camera defaultCamera(const Scene& scene, double fovYDegrees = 60.0);

// A stack of thick slices: a slice axis (sliceAxis) whose spacing is at least 3 times the finest
// in-plane spacing, with more than one slice and not a single image (ACDC: 10 mm over 1.4-1.9 mm
// pixels). Its coronal and sagittal reformats are smears of a few slices: it opens in the
// `cardiac` layout (3D and the acquired short axis) instead of the patient-axis layouts.
bool thickSliceStack(const VolumeSequence& sequence);
// The reference modality's thickSliceStack, for a scene.
bool hasThickSliceReference(const Scene& scene);

// The default camera of a scene shown in `layout`. The layouts of patient-axis slices (2x2,
// 1+3) show the 3D view as their axial slice is shown, from the feet with the patient's left on
// the right and anterior up (AnatomicalView::Inferior), so that a structure lies on the same
// side of the 3D view and of the axial slice; the other layouts defaultCamera (along a slice
// axis as the acquired view shows it, else from the anterior).
Camera layoutCamera(const Scene& scene, LayoutKind layout);

// Switches a scene to `layout` with the layout's own views. A camera still at the previous
// layout's default follows to the new layout's default, and a volume's short-axis cut made for
// the previous camera (acquiredSliceCut) is made again for the new one, keeping the far side;
// a camera the user moved, and clip planes the user set, stay.
void applyLayout(Scene& scene, LayoutKind layout);

// The playback heart rate of a scene that states none: one beat per cycle of the reference
// modality, 60000 / cycleMs, where its file's timing gives a cycle (stated or assumed, see
// VolumeSequence::cycleAssumed) within the clock's (0, 400] bpm; else 60 bpm.
double defaultHeartRate(const Scene& scene);

// The values at two percentiles (fractions in [0,1]) of frame 0's histogram (sampled on at most
// about 200k voxels), over the voxels that carry signal: a volume's padding (fusion/VolumePadding.h:
// the exact minimum where it fills more than half of the grid, the outside of a 3D ultrasound
// sector) is left out, which MR has none of.
std::pair<double, double> valuePercentiles(const VolumeSequence& sequence, double loFraction, double hiFraction);

// Transfer-function range for a data set: robust low and high values (0.5 and 99.5 percentile
// of frame 0) so that a few outliers do not squeeze the useful range.
std::pair<double, double> robustValueRange(const VolumeSequence& sequence);

// The window a preset gets on a data set, from its histogram: "cardiac-mr" and "grayscale" from
// the 1st to the 99.5th percentile (the cavity-to-blood contrast of a cine spans it; the brightest
// half percent, fat and flow artefacts, saturates), "ultrasound" the robust range.
std::pair<double, double> presetWindow(const std::string& preset, const VolumeSequence& sequence);

// The preset over presetWindow(), its opacity per the finest voxel spacing (so the look does
// not depend on how finely the ray samples). Throws std::invalid_argument for an unknown name.
TransferFunction presetForData(const std::string& preset, const VolumeSequence& sequence);

}  // namespace phasecast::fusion
