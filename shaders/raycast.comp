// The single ray-cast pass, as a compute shader over screen tiles: one invocation per pixel
// casts one ray from the eye through the scene, in world coordinates (mm), and writes the
// pixel into the output image at the view's origin. Compute, not fragment: on datacenter GPUs
// a fragment shader runs on a few graphics-capable units only (the same march measured
// 17.5 ms as a fragment shader and 0.73 ms as a compute shader on an H200).
// Variants by prepended defines (render/MarchVariant.h builds them): NUM_VOLUMES, NUM_PLANES,
// NUM_CLIP_PLANES, CROP_BOX, TEMPORAL_BLEND, OVERLAP_MAX, JITTER, COUNT_SAMPLES,
// LAYER_CLIP_PLANES, LAYER_CROP, SHADING_MASK, SKIP_EMPTY, BINDLESS, PROJECTION_MAX /
// PROJECTION_MIN (MIP / MinIP: planes composite over the projected volumes), PAIRED_STEPS (two
// lattice samples fetched per iteration; the same picture). main() is the skeleton of every
// variant; the features put their parts into its segments (raycast/segments.glsl).
// The CPU reference (render/reference/CpuRayCaster.cpp) implements the same optical model step
// by step.
#include "bindings.glsl"
// every parameter: camera, step, layers, clipping (one uniform block) (march_params.glsl)
#include "march_params.glsl"

layout(local_size_x = PC_TILE_X, local_size_y = PC_TILE_Y) in;
layout(binding = PC_IMAGE_OUTPUT, rgba8) uniform writeonly image2D uOutput;
#ifdef COUNT_SAMPLES
// Summed over the picture, deterministic measures of work per frame: volume samples taken (ray
// steps that sample the volumes), those of them with non-zero opacity (what no lossless skipping
// can avoid), brick look-ups of empty-space skipping, volume fetches (one per volume sampled at
// a step: skipping samples only the volumes whose brick there is occupied) and the volumes the
// steps were inside of (the fetches a march without that choice would take).
layout(std430, binding = PC_BUFFER_COUNTERS) buffer Counters {
    uint samplesTaken; uint samplesVisible; uint brickVisits; uint volumeFetches; uint volumesInside;
};
#endif
#include "raycast/jitter.glsl"
#include "raycast/clip.glsl"
#include "raycast/volumes.glsl"
#include "raycast/planes.glsl"
#include "raycast/skip.glsl"
#include "raycast/segments.glsl"

#ifdef COUNT_SAMPLES
void addCounts(March m) {
    if (m.samples > 0u) atomicAdd(samplesTaken, m.samples);
    if (m.visible > 0u) atomicAdd(samplesVisible, m.visible);
    if (m.visits > 0u) atomicAdd(brickVisits, m.visits);
#if NUM_VOLUMES > 0
    if (m.volumeWork.y > 0u) atomicAdd(volumeFetches, m.volumeWork.y);
    if (m.volumeWork.x > 0u) atomicAdd(volumesInside, m.volumeWork.x);
#endif
}
#endif

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, ivec2(uViewport)))) return;
    vec2 ndc = ((vec2(pixel) + 0.5) / uViewport) * 2.0 - 1.0;
    vec3 dir = normalize(uForward + ndc.x * uRightStep + ndc.y * uUpStep);

    March m;
    vec2 span = enterLayers(m, uEye, dir);     // where the ray meets volumes and planes
    if (span.x < span.y) marchSpan(m, pixel, span);  // samples and planes front to back
    vec4 colour = leaveLayers(m);              // planes behind, projections, background
    PC_COUNT(addCounts(m))
    imageStore(uOutput, uViewportOrigin + pixel, colour);
}
