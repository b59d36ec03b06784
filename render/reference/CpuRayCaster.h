// The CPU reference ray caster: the optical model of shaders/raycast.comp step by step in
// double precision (same ray basis, same sample positions, emulated trilinear/bilinear
// texture fetches, same transfer-function table, same compositing). Tests compare GPU
// pictures against it. Slow by design; for small images.
#pragma once

#include "fusion/Image.h"
#include "fusion/SceneFrame.h"

namespace phasecast::render::reference {

fusion::RgbaImage renderReference(const fusion::Scene& scene, const fusion::SceneFrame& frame, ivec2 size);

}  // namespace phasecast::render::reference
