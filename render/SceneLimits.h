// The renderer's limits on a scene: volume and plane layers one ray march composites
// (PC_MAX_VOLUMES, PC_MAX_PLANES in shaders/bindings.glsl). Checked here, once: by GpuScene for
// every scene it holds, and by the commands through io::readScene's layer-count check, so that
// a scene file over them is refused before any of its sources is read.
#pragma once

#include <cstddef>

namespace phasecast::render {

std::size_t maxVolumeLayers();
std::size_t maxPlaneLayers();

// Throws std::invalid_argument ("at most 4 volume modalities, found 40") past either limit.
void checkLayerCounts(std::size_t volumes, std::size_t planes);

}  // namespace phasecast::render
