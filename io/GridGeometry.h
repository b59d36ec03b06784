// Builds a voxel grid's place in the LPS world from the axis vectors a header gives (each
// index axis's step in mm, as NRRD space directions or MetaImage TransformMatrix * spacing):
// spacing is the length of each vector, direction its unit vector. A 2D image gets a third
// axis normal to its plane (right-handed, 1 mm) so that it sits in 3D like any slice.
#pragma once

#include "fusion/VolumeSequence.h"

#include <filesystem>
#include <string>
#include <vector>

namespace phasecast::io {

fusion::VolumeGeometry gridGeometry(const ivec3& dims, const std::vector<dvec3>& axisSteps, const dvec3& origin,
                                    const std::filesystem::path& file, const std::string& field);

}  // namespace phasecast::io
