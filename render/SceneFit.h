// Whether a scene fits the GPU, checked before anything is uploaded: every frame within the
// driver's texture size limits, and what must be resident (two frames of each volume, streamed
// beyond the budget, and the planes) within the GPU memory the driver reports (NVIDIA's
// GL_NVX_gpu_memory_info, AMD's GL_ATI_meminfo; other drivers, llvmpipe included, do not say).
// A texture that does not fit ends with exit 4 and the sizes, never a black picture.
#pragma once

#include "fusion/Scene.h"

#include <cstdint>

namespace phasecast::render {

// The bytes the scene's frames take as textures (volumes at their sample size, planes RGBA8).
std::uint64_t sceneTextureBytes(const fusion::Scene& scene);

// What the scene needs at the least: two frames of each volume (sequences over the GPU budget
// stream through a ring of frames) and every plane frame.
std::uint64_t minimumTextureBytes(const fusion::Scene& scene);

// Throws ContextError naming the layer, its size and the limit. Needs a current context.
void checkSceneFitsGpu(const fusion::Scene& scene);

// After an upload: a GL_OUT_OF_MEMORY from the driver becomes ContextError with the sizes.
void checkUploadSucceeded(const fusion::Scene& scene);

}  // namespace phasecast::render
