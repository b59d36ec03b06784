// The march's parameters: one std140 uniform block, declared here once for both languages.
// raycast.comp includes this file as GLSL; render/MarchParams.h includes it as C++, with the
// GLSL type names aliased to glm's, and uploads the struct as it is. Valid in both languages
// because of one rule: every vec3 is followed by a scalar and every group starts on 16 bytes,
// so that C++'s packing and std140's coincide (render/MarchParams.h asserts the offsets; the
// MarchParamsLayout test compares every member with the offset the driver reports). No mat3 (a
// std140 mat3 has padded columns): the gradient matrix is a mat4 whose upper-left 3x3 is used.
// Arrays are sized by the renderer's limits; the variant's NUM_VOLUMES etc. bound the loops.
#pragma once
#include "bindings.glsl"

#define PC_MAX_LAYERS (PC_MAX_VOLUMES + PC_MAX_PLANES)       /* layer index: volume i, plane PC_MAX_VOLUMES + j */
#define PC_MAX_LAYER_CLIP_PLANES (PC_MAX_CLIP_PLANES * PC_MAX_LAYERS)

// Volume i of the frame.
struct MarchVolume {
    mat4 textureFromWorld;
    mat4 gradientFromDifferences;  // upper-left 3x3: world gradient (transfer units/mm) = M * differences
    vec4 shading;                  // ambient, diffuse, specular, shininess
    vec3 gradientDelta;            // one voxel per axis in texture coordinates
    float transferRow;             // texture row of the layer's transfer function
    vec3 brickScale;               // bricks per texture unit: dims / brick voxels
    float blend;                   // weight of frame b (TEMPORAL_BLEND)
    vec3 brickOffset;              // 0.5 / brick voxels: brick = tc * scale - offset
    float unitStepsPerStep;        // unitDistanceMm / step: undoes the table's step correction (projections)
    vec3 occupiedLo;               // texture-coordinate box around the occupied bricks of frames a and b
    float pad0;
    vec3 occupiedHi;
    float pad1;
    ivec3 bricks;
    int pad2;
    vec2 tfFromTexel;              // transfer coordinate = texel * x + y
    ivec2 occupancyZ;              // z offsets of frame a and frame b in the occupancy stack
};

// Ultrasound plane j of the frame.
struct MarchPlane {
    mat4 planeFromWorld;
    vec2 window;     // gray' = gray * x + y
    float opacity;
    float blend;     // weight of frame b (TEMPORAL_BLEND)
    int colourMap;   // -1 colour frame, 0 gray, 1 hot, 2 cool
    int pad0;
    int pad1;
    int pad2;
};

// One of a layer's own clip planes (keep dot(n, x) + d >= 0), with the layer it cuts.
struct MarchLayerClip {
    vec4 plane;
    int owner;
    int pad0;
    int pad1;
    int pad2;
};

// A layer's own crop box; +-1e30 where the layer has none (LAYER_CROP).
struct MarchCrop {
    vec3 lo;
    float pad0;
    vec3 hi;
    float pad1;
};

#ifdef __cplusplus
struct MarchParams {
#else
layout(std140, binding = PC_UNIFORM_MARCH) uniform MarchParams {
#endif
    vec3 uEye;
    float uStep;            // mm between samples
    vec3 uForward;          // unit view direction
    float uTermination;
    vec3 uRightStep;        // right * tan(fov/2) * aspect
    uint uJitterSeed;
    vec3 uUpStep;           // up * tan(fov/2)
    int uMaxSteps;
    vec3 uBackground;
    float uPad0;
    vec3 uLightDirection;   // unit, world, towards the light (the eye): SHADING_MASK
    float uPad1;
    vec2 uViewport;         // size of the view in pixels
    ivec2 uViewportOrigin;  // its lower-left pixel in the output image
    vec3 uCropLo;           // the scene's crop box (CROP_BOX)
    float uPad2;
    vec3 uCropHi;
    float uPad3;
    vec4 uClipPlanes[PC_MAX_CLIP_PLANES];  // the scene's (NUM_CLIP_PLANES)
    MarchVolume uVolumes[PC_MAX_VOLUMES];
    MarchPlane uPlanes[PC_MAX_PLANES];
    MarchLayerClip uLayerClips[PC_MAX_LAYER_CLIP_PLANES];  // LAYER_CLIP_PLANES of them
    MarchCrop uLayerCrops[PC_MAX_LAYERS];
};
