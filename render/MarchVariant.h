// The variant of the march (shaders/raycast.comp) as one value: what the ray caster derives
// from a scene frame (RayCaster::variant) and the tests enumerate (ShaderVariants), turned into
// the shader's #defines in one place. A new march feature is a member here and its define.
#pragma once

#include "fusion/Math.h"

#include <string>
#include <vector>

namespace phasecast::render {

enum class MarchProjection { None, Maximum, Minimum };  // PROJECTION_MAX / PROJECTION_MIN

struct MarchVariant {
    int volumes = 0;          // NUM_VOLUMES
    int planes = 0;           // NUM_PLANES
    int clipPlanes = 0;       // NUM_CLIP_PLANES: the scene's
    int layerClipPlanes = 0;  // LAYER_CLIP_PLANES: the layers' own, all together
    bool cropBox = false;     // CROP_BOX: the scene's
    bool layerCrop = false;   // LAYER_CROP: some layer has its own
    unsigned shadingMask = 0;  // SHADING_MASK: bit i, volume i is lit
    MarchProjection projection = MarchProjection::None;
    // TEMPORAL_BLEND when either is set: bit i, volume (plane) i blends its two frames.
    unsigned volumeBlend = 0, planeBlend = 0;
    bool overlapMax = false;    // OVERLAP_MAX: the most opaque overlapping sample wins
    bool jitter = false;        // JITTER: seeded per-pixel offset of the first sample
    bool bindless = false;      // BINDLESS: samplers as 64-bit handles (GL_ARB_bindless_texture)
    bool skipEmpty = false;     // SKIP_EMPTY: empty-space skipping over occupancy bricks
    bool pairedSteps = true;    // PAIRED_STEPS (the default): two lattice samples an iteration
    bool countSamples = false;  // COUNT_SAMPLES: work counters (RayCaster::countMarch)
    ivec2 tile{0, 0};           // PC_TILE_X / PC_TILE_Y; 0: bindings.glsl's

    // The #defines raycast.comp is compiled with, and the same joined (the program cache's key).
    std::vector<std::string> defines() const;
    std::string key() const;

    bool operator==(const MarchVariant&) const = default;

    // The on/off features, each with its define: what a test enumerates to build every one.
    struct Switch {
        const char* define;
        bool MarchVariant::*member;
    };
    static const std::vector<Switch>& switches();
};

}  // namespace phasecast::render
