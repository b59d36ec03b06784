// The single ray-cast pass, as a compute shader over screen tiles: one invocation per pixel
// casts one ray from the eye through the scene, in world coordinates (mm), and writes the
// pixel into the output image at the view's origin. Compute, not fragment: on datacenter GPUs
// a fragment shader runs on a few graphics-capable units only (the same march measured
// 17.5 ms as a fragment shader and 0.73 ms as a compute shader on an H200).
// Variants by prepended defines: NUM_VOLUMES, NUM_PLANES, NUM_CLIP_PLANES, CROP_BOX,
// TEMPORAL_BLEND, OVERLAP_MAX, JITTER, COUNT_SAMPLES, LAYER_CLIP_PLANES, LAYER_CROP, SHADING_MASK,
// PROJECTION_MAX / PROJECTION_MIN (MIP / MinIP: planes composite over the projected volumes),
// PAIRED_STEPS (two lattice samples fetched per iteration; the same picture).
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



void compositeUnder(inout vec4 acc, vec4 c) {
    float w = (1.0 - acc.a) * c.a;
    acc.rgb += w * c.rgb;
    acc.a += w;
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, ivec2(uViewport)))) return;
    vec2 fragCoord = vec2(pixel) + 0.5;
    vec2 ndc = (fragCoord / uViewport) * 2.0 - 1.0;
    vec3 dir = normalize(uForward + ndc.x * uRightStep + ndc.y * uUpStep);
    vec3 eye = uEye;

    float t0 = 1.0e30, t1 = -1.0e30;
#if NUM_VOLUMES > 0
    VolumeRay rays[NUM_VOLUMES];
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        vec2 span = volumeInterval(i, eye, dir, rays[i]);
#ifdef SKIP_EMPTY
        rays[i].occupied = occupiedSpan(i, rays[i]);
#endif
        if (span.x < span.y) {
            t0 = min(t0, span.x);
            t1 = max(t1, span.y);
        }
    }
#endif
#if NUM_PLANES > 0
    PlaneHits planeHits;
    for (int i = 0; i < NUM_PLANES; ++i) {
        PlaneHit h = intersectPlane(i, eye, dir);
        bool hit = h.t > 0.0 && survivesPlaneClipping(i, eye + h.t * dir);
        planeHits.t[i] = hit ? h.t : NO_PLANE_HIT;
        planeHits.uv[i] = h.uv;
        if (hit) {
            t0 = min(t0, h.t);
            t1 = max(t1, h.t);
        }
    }
    float nextHit = nearestPlaneHit(planeHits);  // depth of the nearest plane not composited yet
#endif
    t0 = max(t0, 0.0);
    clipInterval(eye, dir, t0, t1);

    vec4 acc = vec4(0.0);
#ifdef PROJECTION
    float extremes[NUM_VOLUMES];
    startProjection(extremes);
#endif
#ifdef COUNT_SAMPLES
    uint samples = 0u, visible = 0u, visits = 0u;
#endif
#if NUM_VOLUMES > 0
    uvec2 volumeWork = uvec2(0u);  // volumes inside, volumes fetched (sampleVolumes)
#endif
    if (t0 < t1) {
#ifdef JITTER
        float offset = jitterOffset(uvec2(pixel), uJitterSeed);
#else
        float offset = 0.5;
#endif
        int steps = min(int(ceil((t1 - t0) / uStep)), uMaxSteps);
#if defined(SKIP_EMPTY) && NUM_VOLUMES > 0
        float occupiedUntil = -1.0;  // samples before this parameter lie in occupied bricks
        uint occupiedVolumes = ALL_VOLUMES;  // the volumes occupied there
#elif NUM_VOLUMES > 0
        const uint occupiedVolumes = ALL_VOLUMES;
#endif
        for (int k = 0; k < steps; ++k) {
            float t = t0 + (float(k) + offset) * uStep;
            if (t > t1) break;
#if defined(SKIP_EMPTY) && NUM_VOLUMES > 0
            if (t >= occupiedUntil) {
#ifdef COUNT_SAMPLES
                ++visits;
#endif
                float known;
                if (!occupiedAt(rays, t, known, occupiedVolumes)) {
                    if (known > t1) break;
                    // Leap to the last lattice sample before `known`; the loop's ++k then
                    // takes the first one past it.
                    k = max(k, int(ceil((known - t0) / uStep - offset)) - 1);
                    continue;
                }
                occupiedUntil = known;
            }
#endif
#if NUM_PLANES > 0
            while (nextHit <= t) {
                compositeUnder(acc, takePlaneHit(planeHits, nextHit));
                nextHit = nearestPlaneHit(planeHits);
            }
#endif
#if NUM_VOLUMES > 0
#ifdef PROJECTION
            projectVolumes(rays, t, extremes);
#else
            vec4 sampled = sampleVolumes(rays, t, occupiedVolumes, volumeWork);
#ifdef PAIRED_STEPS
            // The next lattice sample too, fetched before this one is composited: the march is
            // bound by each ray's chain of dependent fetches (texel, then its transfer-function
            // entry), and two independent chains a step halve its length. Taken only where the
            // next step lies in the same occupied run (the same candidate volumes); otherwise it
            // is fetched and dropped. The composite order, and so the picture, is unchanged.
            float tNext = t0 + (float(k + 1) + offset) * uStep;
            bool paired = k + 1 < steps && tNext <= t1;
#ifdef SKIP_EMPTY
            paired = paired && tNext < occupiedUntil;
#endif
            uvec2 nextWork = uvec2(0u);
            vec4 sampledNext = sampleVolumes(rays, tNext, occupiedVolumes, nextWork);
#endif
            compositeUnder(acc, sampled);
#ifdef COUNT_SAMPLES
            if (sampled.a > 0.0) ++visible;
#endif
#endif
#ifdef COUNT_SAMPLES
            ++samples;
#endif
#endif
            if (acc.a >= uTermination) break;
#if defined(PAIRED_STEPS) && NUM_VOLUMES > 0 && !defined(PROJECTION)
            if (paired) {
                ++k;
#if NUM_PLANES > 0
                while (nextHit <= tNext) {
                    compositeUnder(acc, takePlaneHit(planeHits, nextHit));
                    nextHit = nearestPlaneHit(planeHits);
                }
#endif
                compositeUnder(acc, sampledNext);
                volumeWork += nextWork;
#ifdef COUNT_SAMPLES
                if (sampledNext.a > 0.0) ++visible;
                ++samples;
#endif
                if (acc.a >= uTermination) break;
            }
#endif
        }
    }
#if NUM_PLANES > 0
    // Planes behind the last sample, or with no volume along the ray at all.
    while (acc.a < uTermination && nextHit < NO_PLANE_HIT) {
        compositeUnder(acc, takePlaneHit(planeHits, nextHit));
        nextHit = nearestPlaneHit(planeHits);
    }
#endif
#ifdef PROJECTION
    compositeUnder(acc, projectedSample(extremes));
#endif
#ifdef COUNT_SAMPLES
    if (samples > 0u) atomicAdd(samplesTaken, samples);
    if (visible > 0u) atomicAdd(samplesVisible, visible);
    if (visits > 0u) atomicAdd(brickVisits, visits);
#if NUM_VOLUMES > 0
    if (volumeWork.y > 0u) atomicAdd(volumeFetches, volumeWork.y);
    if (volumeWork.x > 0u) atomicAdd(volumesInside, volumeWork.x);
#endif
#endif
    imageStore(uOutput, uViewportOrigin + pixel, vec4(acc.rgb + (1.0 - acc.a) * uBackground, 1.0));
}
