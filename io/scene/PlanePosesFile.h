// Plane poses as JSON: how a user says where `phasecast simulate-us` cuts its planes, and how
// the ground truth of the cut planes is written beside them (docs/SCENE_FORMAT.md).
//
//   {"planes": [{"name": "mid", "centre": [x, y, z], "uAxis": [...], "vAxis": [...],
//                "pixelSizeMm": [0.8, 0.8], "size": [192, 192],
//                "sector": {"halfAngleDegrees": 40, "nearMm": 0, "farMm": 1e9, "enabled": true}}]}
//
// "centre" places the middle of the image; "origin" (the centre of pixel (0, 0)) may be given
// instead. Axes are LPS world directions; they are normalized, and vAxis is made orthogonal
// to uAxis.
#pragma once

#include "fusion/SimulatedUltrasound.h"
#include "io/output/OutputFile.h"

#include <filesystem>
#include <string>
#include <vector>

namespace phasecast::io {

struct NamedPlanePose {
    std::string name;
    fusion::PlanePose pose;
    fusion::Sector sector;
};

std::vector<NamedPlanePose> readPlanePoses(const std::filesystem::path& file);
void writePlanePoses(const std::vector<NamedPlanePose>& planes, const std::filesystem::path& file,
                     Overwrite overwrite = Overwrite::Yes);

}  // namespace phasecast::io
