// The CPU reference of the slice and plane views: draws a fusion::SliceDrawing as
// shaders/reslice.comp does, in double precision, with the volumes sampled by fusion's
// TrilinearSampler (the one CPU trilinear sampler) and the plane's RGBA8 texels
// (fusion::planeTexels) filtered bilinearly as a GL texture with clamp to edge. For tests.
#pragma once

#include "fusion/Image.h"
#include "fusion/SliceDrawing.h"

namespace phasecast::render::reference {

fusion::RgbaImage resliceReference(const fusion::Scene& scene, const fusion::SceneFrame& frame,
                                   const fusion::SliceDrawing& drawing);

}  // namespace phasecast::render::reference
