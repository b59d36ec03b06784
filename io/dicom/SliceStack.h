// Places a stack of parallel 2D slices (DICOM single-frame images) on one voxel grid: slices
// sorted by their Image Position (Patient) along the normal of the Image Orientation, the slice
// pitch taken from the positions (not from Slice Thickness, which may overlap or leave gaps).
// Pure geometry; throws InputError naming the DICOM tag when the slices do not form a grid.
#pragma once

#include "fusion/VolumeSequence.h"

#include <filesystem>
#include <vector>

namespace phasecast::io {

struct SlicePlane {
    dvec3 rowDirection{1.0, 0.0, 0.0};     // (0020,0037) first triplet: along a row
    dvec3 columnDirection{0.0, 1.0, 0.0};  // (0020,0037) second triplet: down a column
    dvec2 pixelSpacing{1.0, 1.0};          // x (between columns), y (between rows), mm
    int columns = 0;
    int rows = 0;
};

struct SliceStack {
    fusion::VolumeGeometry geometry;
    std::vector<std::size_t> order;  // order[z] = index into the positions given
};

// The unit normal row x column; throws for a degenerate or non-orthogonal orientation.
dvec3 sliceNormal(const SlicePlane& plane, const std::filesystem::path& file);

// positions: one Image Position (Patient) per distinct slice. singleSliceSpacing is the z
// spacing used when there is one slice (Spacing Between Slices or Slice Thickness; 1 if 0).
SliceStack stackSlices(const std::vector<dvec3>& positions, const SlicePlane& plane,
                       double singleSliceSpacing, const std::filesystem::path& file);

// Distance of each position along the normal, for grouping files into slice positions.
double distanceAlong(const dvec3& position, const dvec3& normal);

}  // namespace phasecast::io
