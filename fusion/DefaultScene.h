// A scene for one volume sequence opened on its own: the cardiac MR transfer function over
// the data's value range and a camera looking at it from the patient's anterior side.
#pragma once

#include "fusion/Scene.h"

#include <memory>
#include <string>

namespace phasecast::fusion {

Scene sceneForVolume(std::shared_ptr<const VolumeSequence> sequence, const std::string& name = "MR",
                     const std::string& source = {});

// Transfer-function range for a data set: robust low and high values (0.5 and 99.5 percentile
// of frame 0) so that a few outliers do not squeeze the useful range.
std::pair<double, double> robustValueRange(const VolumeSequence& sequence);

}  // namespace phasecast::fusion
