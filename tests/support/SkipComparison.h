// One frame marched twice, without and with empty-space skipping: the counted work and the
// picture of each, for the tests that hold skipping to the unskipped march (the same visible
// samples, the same picture); and the unskipped march's samples beside the CPU reference's.
// Needs a current GL context.
#pragma once

#include "fusion/Image.h"
#include "fusion/Scene.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"
#include "render/reference/CpuRayCaster.h"

#include <cstdint>

namespace phasecast::test {

struct SkipComparison {
    render::RayCaster::MarchCounts full, skipped;
    fusion::RgbaImage unskipped, picture;  // without and with skipping
};

// Leaves scene.render.skipEmptySpace on.
inline SkipComparison marchWithAndWithoutSkipping(fusion::Scene& scene, const fusion::SceneFrame& frame,
                                                  const render::GpuScene& gpu, render::RayCaster& caster, ivec2 size) {
    SkipComparison c;
    scene.render.skipEmptySpace = false;
    c.full = caster.countMarch(scene, frame, gpu, size);
    c.unskipped = caster.render(scene, frame, gpu, size);
    scene.render.skipEmptySpace = true;
    c.skipped = caster.countMarch(scene, frame, gpu, size);
    c.picture = caster.render(scene, frame, gpu, size);
    return c;
}

struct ReferenceSamples {
    std::uint64_t march = 0, reference = 0;
};

// The samples of the unskipped march and of the CPU reference for one frame (leaves
// scene.render.skipEmptySpace off): the same ray lattice, so they must agree.
inline ReferenceSamples unskippedAndReferenceSamples(fusion::Scene& scene, const fusion::SceneFrame& frame, ivec2 size) {
    scene.render.skipEmptySpace = false;
    ReferenceSamples r;
    render::reference::renderReference(scene, frame, size, &r.reference);
    render::GpuScene gpu;
    gpu.sync(scene);
    render::RayCaster caster;
    r.march = caster.countSamples(scene, frame, gpu, size);
    return r;
}

}  // namespace phasecast::test
