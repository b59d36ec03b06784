// The CPU reference ray caster: the optical model of shaders/raycast.comp step by step in
// double precision (same ray basis, same sample positions, emulated trilinear/bilinear
// texture fetches, same transfer-function table, same compositing). Tests compare GPU
// pictures against it. Slow by design; for small images.
#pragma once

#include "fusion/Image.h"
#include "fusion/SceneFrame.h"

#include <cstdint>

namespace phasecast::render::reference {

// `samplesTaken`, when given, receives the number of volume samples the march took: the count
// the GPU's COUNT_SAMPLES variant must reproduce without empty-space skipping.
fusion::RgbaImage renderReference(const fusion::Scene& scene, const fusion::SceneFrame& frame, ivec2 size,
                                  std::uint64_t* samplesTaken = nullptr);

}  // namespace phasecast::render::reference
