// The single ray-cast pass: one ray per pixel from the eye through the scene, in world
// coordinates (mm). Variants by prepended defines: NUM_VOLUMES, NUM_PLANES, NUM_CLIP_PLANES,
// CROP_BOX, TEMPORAL_BLEND, OVERLAP_MAX, JITTER. The CPU reference (render/reference/
// CpuRayCaster.cpp) implements the same optical model step by step.
#include "bindings.glsl"
#include "raycast/jitter.glsl"
#include "raycast/clip.glsl"
#include "raycast/volumes.glsl"
#include "raycast/planes.glsl"

uniform vec3 uEye;
uniform vec3 uForward;    // unit view direction
uniform vec3 uRightStep;  // right * tan(fov/2) * aspect
uniform vec3 uUpStep;     // up * tan(fov/2)
uniform vec2 uViewport;
uniform float uStep;      // mm between samples
uniform float uTermination;
uniform vec3 uBackground;
uniform uint uJitterSeed;
uniform int uMaxSteps;

out vec4 fragColour;

void compositeUnder(inout vec4 acc, vec4 c) {
    float w = (1.0 - acc.a) * c.a;
    acc.rgb += w * c.rgb;
    acc.a += w;
}

void main() {
    vec2 ndc = (gl_FragCoord.xy / uViewport) * 2.0 - 1.0;
    vec3 dir = normalize(uForward + ndc.x * uRightStep + ndc.y * uUpStep);
    vec3 eye = uEye;

    float t0 = 1.0e30, t1 = -1.0e30;
#if NUM_VOLUMES > 0
    VolumeRay rays[NUM_VOLUMES];
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        vec2 span = volumeInterval(i, eye, dir, rays[i]);
        if (span.x < span.y) {
            t0 = min(t0, span.x);
            t1 = max(t1, span.y);
        }
    }
#endif
#if NUM_PLANES > 0
    PlaneHit hits[NUM_PLANES];
    int hitCount = 0;
    for (int i = 0; i < NUM_PLANES; ++i) {
        PlaneHit h = intersectPlane(i, eye, dir);
        if (h.t > 0.0 && survivesClipping(eye + h.t * dir)) {
            // Insertion into the sorted list of hits (front to back).
            int j = hitCount++;
            while (j > 0 && hits[j - 1].t > h.t) {
                hits[j] = hits[j - 1];
                --j;
            }
            hits[j] = h;
            t0 = min(t0, h.t);
            t1 = max(t1, h.t);
        }
    }
    int nextHit = 0;
#endif
    t0 = max(t0, 0.0);
    clipInterval(eye, dir, t0, t1);

    vec4 acc = vec4(0.0);
    if (t0 < t1) {
#ifdef JITTER
        float offset = jitterOffset(uvec2(gl_FragCoord.xy), uJitterSeed);
#else
        float offset = 0.5;
#endif
        int steps = min(int(ceil((t1 - t0) / uStep)), uMaxSteps);
        for (int k = 0; k < steps; ++k) {
            float t = t0 + (float(k) + offset) * uStep;
            if (t > t1) break;
#if NUM_PLANES > 0
            while (nextHit < hitCount && hits[nextHit].t <= t) {
                compositeUnder(acc, shadePlane(hits[nextHit].index, hits[nextHit].uv));
                ++nextHit;
            }
#endif
#if NUM_VOLUMES > 0
            compositeUnder(acc, sampleVolumes(rays, t));
#endif
            if (acc.a >= uTermination) break;
        }
    }
#if NUM_PLANES > 0
    // Planes behind the last sample, or with no volume along the ray at all.
    while (acc.a < uTermination && nextHit < hitCount) {
        compositeUnder(acc, shadePlane(hits[nextHit].index, hits[nextHit].uv));
        ++nextHit;
    }
#endif
    fragColour = vec4(acc.rgb + (1.0 - acc.a) * uBackground, 1.0);
}
