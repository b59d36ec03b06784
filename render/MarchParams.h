// The march's parameters as the C++ side of shaders/march_params.glsl: the same declaration,
// read with GLSL's type names aliased to glm's, uploaded to a uniform buffer as it is. The
// asserts below and the MarchParamsLayout test (every member's offset as the driver reports it)
// keep the two languages' layouts the same.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>

#include "bindings.glsl"

namespace phasecast::render::march {

using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using ivec2 = glm::ivec2;
using ivec3 = glm::ivec3;
using mat4 = glm::mat4;
using uint = std::uint32_t;

#include "march_params.glsl"

static_assert(sizeof(vec3) == 12 && sizeof(mat4) == 64, "glm types must be tightly packed (no SIMD alignment)");
static_assert(sizeof(MarchVolume) == 256 && sizeof(MarchPlane) == 96 && sizeof(MarchLayerClip) == 32 &&
                  sizeof(MarchCrop) == 32,
              "std140 array strides: multiples of 16");
static_assert(offsetof(MarchVolume, transferRow) == 156 && offsetof(MarchVolume, tfFromTexel) == 240 &&
                  offsetof(MarchVolume, occupancyZ) == 248,
              "MarchVolume as std140 lays it out");
static_assert(offsetof(MarchParams, uViewport) == 96 && offsetof(MarchParams, uClipPlanes) == 144 &&
                  offsetof(MarchParams, uVolumes) == 208,
              "MarchParams as std140 lays it out");
static_assert(offsetof(MarchParams, uPlanes) == 208 + PC_MAX_VOLUMES * 256 &&
                  offsetof(MarchParams, uLayerClips) == 208 + PC_MAX_VOLUMES * 256 + PC_MAX_PLANES * 96 &&
                  sizeof(MarchParams) % 16 == 0,
              "MarchParams as std140 lays it out");

}  // namespace phasecast::render::march

namespace phasecast::render {
using march::MarchParams;
}
