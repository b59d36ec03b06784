// A scene for one volume sequence opened on its own: the cardiac MR transfer function over
// the data's histogram window (presetForData) and a camera looking at it from the patient's anterior side.
#pragma once

#include "fusion/Scene.h"

#include <memory>
#include <string>

namespace phasecast::fusion {

Scene sceneForVolume(std::shared_ptr<const VolumeSequence> sequence, const std::string& name = "MR",
                     const std::string& source = {});

// The values at two percentiles (fractions in [0,1]) of frame 0's histogram (sampled on at most
// about 200k voxels).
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
