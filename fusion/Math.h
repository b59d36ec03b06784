// Common math types for phasecast: GLM in double precision for geometry (mm, LPS),
// matrices named aFromB so that products read right to left.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace phasecast {

using dvec2 = glm::dvec2;
using dvec3 = glm::dvec3;
using dvec4 = glm::dvec4;
using dmat3 = glm::dmat3;
using dmat4 = glm::dmat4;
using ivec2 = glm::ivec2;
using ivec3 = glm::ivec3;

// Applies an affine 4x4 to a point / a direction.
inline dvec3 transformPoint(const dmat4& m, const dvec3& p) { return dvec3(m * dvec4(p, 1.0)); }
inline dvec3 transformVector(const dmat4& m, const dvec3& v) { return dvec3(m * dvec4(v, 0.0)); }

}  // namespace phasecast
