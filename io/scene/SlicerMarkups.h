// 3D Slicer markups files (.mrk.json, Slicer's markups schema v1.0.x): the control points of
// point-list ("Fiducial") markups, read in LPS millimetres whatever the file's
// coordinateSystem (LPS or RAS) and coordinateUnits (mm or um), and written as LPS mm so that a
// Slicer user's fiducials come in and ours go out. Landmark pairs are two such lists, one per
// modality, paired by label; a pair held out of the fit (the target of the TRE) has its control
// points' "description" say "held-out target", written and read here alone.
#pragma once

#include "fusion/Landmarks.h"
#include "io/output/OutputFile.h"
#include "io/scene/LandmarkFile.h"

#include <filesystem>
#include <string>
#include <vector>

namespace phasecast::io {

struct MarkupPoint {
    std::string label;
    dvec3 lps{0.0};       // mm
    bool target = false;  // a held-out target: "description": "held-out target"
};

struct MarkupList {
    std::string name;
    std::vector<MarkupPoint> points;  // defined points only (no "undefined" positions)
};

// Every Fiducial markup of the file (other types are skipped). Throws InputError naming the
// JSON pointer of a malformed field; the file and its points within LandmarkFile.h's bounds
// (MaxLandmarkFileBytes, MaxLandmarkPoints over all its lists).
std::vector<MarkupList> readSlicerMarkups(const std::filesystem::path& file);
std::vector<MarkupList> parseSlicerMarkups(const std::string& text, const std::filesystem::path& file);
// Writes one Fiducial markup per list, LPS, mm.
void writeSlicerMarkups(const std::vector<MarkupList>& lists, const std::filesystem::path& file, Overwrite overwrite);

// Pairs points with the same label (a[i] from `reference`, b[i] from `moving`), in the
// reference's order: into `heldOut` where the reference's point is a target, else into `fit`.
// Throws InputError (naming `movingFile`) for a label of the reference that the moving list
// lacks or has twice.
LandmarkFile pairByLabel(const MarkupList& reference, const MarkupList& moving, const std::filesystem::path& movingFile);

}  // namespace phasecast::io
