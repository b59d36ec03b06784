// Volume modalities: each entered through its own texture-from-world matrix, sampled
// trilinearly from the texture of its current frame (blended with the next frame when
// TEMPORAL_BLEND), classified by its row of the transfer-function texture, whose opacity is
// baked for the step length, and lit when its bit of SHADING_MASK is set (raycast/shading.glsl).
// Overlapping samples combine by OVERLAP_MAX (most opaque wins) or, by default, as independent
// absorbers with opacity-weighted colour. PROJECTION_MAX / PROJECTION_MIN keep each volume's
// extreme value along the ray instead (MIP, MinIP), classified once at the end.
#pragma once
#include "bindings.glsl"

#if NUM_VOLUMES > 0
PC_SAMPLER(PC_UNIT_VOLUME_A) uniform sampler3D uVolumeA[NUM_VOLUMES];
#ifdef TEMPORAL_BLEND
#ifndef VOLUME_BLEND_MASK
#define VOLUME_BLEND_MASK 0xffu  /* bit i: volume i blends its two frames */
#endif
PC_SAMPLER(PC_UNIT_VOLUME_B) uniform sampler3D uVolumeB[NUM_VOLUMES];
#endif
PC_SAMPLER(PC_UNIT_TRANSFER) uniform sampler2D uTransfer;
// uVolumes[i]: texture-from-world, transfer coordinate and row, blend weight (march_params.glsl)
#include "march_params.glsl"

// Per-ray: each volume's texture coordinate at t = 0 and its change per mm, the parameter
// interval inside its texture box and its own clipping, and the headlight's half vector; with
// SKIP_EMPTY also the part of the span inside the box around the occupied bricks
// (raycast/skip.glsl).
struct VolumeRay {
    vec3 origin;
    vec3 dir;
    vec2 span;
    vec3 halfway;
#ifdef SKIP_EMPTY
    vec2 occupied;
#endif
};

#include "raycast/shading.glsl"

// Entry and exit of the ray o + t d through volume i's [0,1]^3 texture box, cut by the layer's
// own clipping (the scene's is applied to the whole ray by the caller).
vec2 volumeInterval(int i, vec3 o, vec3 d, out VolumeRay ray) {
    ray.origin = (uVolumes[i].textureFromWorld * vec4(o, 1.0)).xyz;
    ray.dir = (uVolumes[i].textureFromWorld * vec4(d, 0.0)).xyz;
    vec3 inv = 1.0 / ray.dir;
    vec3 a = (vec3(0.0) - ray.origin) * inv, b = (vec3(1.0) - ray.origin) * inv;
    vec3 lo = min(a, b), hi = max(a, b);
    ray.span = vec2(max(lo.x, max(lo.y, lo.z)), min(hi.x, min(hi.y, hi.z)));
    clipLayerInterval(i, o, d, ray.span.x, ray.span.y);
    ray.halfway = headlightHalfway(d);
    return ray.span;
}

// The texel of volume i at texture coordinate tc, blended in time.
float volumeTexel(int i, vec3 tc) {
    float texel = texture(uVolumeA[i], tc).r;
#ifdef TEMPORAL_BLEND
    if (((VOLUME_BLEND_MASK >> uint(i)) & 1u) != 0u) texel = mix(texel, texture(uVolumeB[i], tc).r, uVolumes[i].blend);
#endif
    return texel;
}

// Colour and step-corrected opacity of a texel of volume i.
vec4 classifyTexel(int i, float texel) {
    float u = clamp(texel * uVolumes[i].tfFromTexel.x + uVolumes[i].tfFromTexel.y, 0.0, 1.0);
    vec2 at = vec2((u * float(PC_TF_SIZE - 1) + 0.5) / float(PC_TF_SIZE), uVolumes[i].transferRow);
    // Opacity is already scaled by the layer's opacity and corrected for the step
    // (TransferFunction::marchTable): no pow() per sample.
    return texture(uTransfer, at);
}

vec4 classifyVolume(int i, vec3 tc, VolumeRay ray) {
    vec4 c = classifyTexel(i, volumeTexel(i, tc));
#ifdef SHADING_MASK
    if (((SHADING_MASK >> i) & 1) != 0 && c.a > 0.0) c.rgb = shadeSample(i, tc, c.rgb, ray.halfway);
#endif
    return c;
}

bool insideVolume(VolumeRay ray, float t) { return t >= ray.span.x && t <= ray.span.y; }

const uint ALL_VOLUMES = 0xffffffffu;

// Whether volume i is sampled at t: inside its span, and among `candidates` (bit i: volume i;
// empty-space skipping clears the bits of volumes whose brick there is transparent). `work`
// counts the volumes the ray is inside of (x) and those of them sampled (y).
bool sampledVolume(VolumeRay rays[NUM_VOLUMES], int i, float t, uint candidates, inout uvec2 work) {
    if (!insideVolume(rays[i], t)) return false;
    ++work.x;
#if NUM_VOLUMES > 1
    // With one volume a sampled step is an occupied one: no bit to test.
    if (((candidates >> uint(i)) & 1u) == 0u) return false;
#endif
    ++work.y;
    return true;
}

// The combined sample at parameter t of the volumes among `candidates` (premultiplied colour
// not applied yet).
vec4 sampleVolumes(VolumeRay rays[NUM_VOLUMES], float t, uint candidates, inout uvec2 work) {
#ifdef OVERLAP_MAX
    vec4 best = vec4(0.0);
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        if (sampledVolume(rays, i, t, candidates, work)) {
            vec4 c = classifyVolume(i, rays[i].origin + t * rays[i].dir, rays[i]);
            if (c.a > best.a) best = c;
        }
    }
    return best;
#else
    float transparency = 1.0;
    vec3 colour = vec3(0.0);
    float alphaSum = 0.0;
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        if (sampledVolume(rays, i, t, candidates, work)) {
            vec4 c = classifyVolume(i, rays[i].origin + t * rays[i].dir, rays[i]);
            transparency *= 1.0 - c.a;
            colour += c.a * c.rgb;
            alphaSum += c.a;
        }
    }
    return alphaSum > 0.0 ? vec4(colour / alphaSum, 1.0 - transparency) : vec4(0.0);
#endif
}

#if defined(PROJECTION_MAX) || defined(PROJECTION_MIN)
#define PROJECTION

#ifdef PROJECTION_MAX
const float NO_SAMPLE = -1.0e30;
#else
const float NO_SAMPLE = 1.0e30;
#endif

void startProjection(out float extremes[NUM_VOLUMES]) {
    for (int i = 0; i < NUM_VOLUMES; ++i) extremes[i] = NO_SAMPLE;
}

// Keeps each volume's largest (smallest) texel along the ray.
void projectVolumes(VolumeRay rays[NUM_VOLUMES], float t, inout float extremes[NUM_VOLUMES]) {
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        if (insideVolume(rays[i], t)) {
            float texel = volumeTexel(i, rays[i].origin + t * rays[i].dir);
#ifdef PROJECTION_MAX
            extremes[i] = max(extremes[i], texel);
#else
            extremes[i] = min(extremes[i], texel);
#endif
        }
    }
}

// The projected volumes as one sample: each extreme classified with the layer's opacity (the
// table's step correction undone, once per pixel), combined as independent absorbers.
vec4 projectedSample(float extremes[NUM_VOLUMES]) {
    float transparency = 1.0;
    vec3 colour = vec3(0.0);
    float alphaSum = 0.0;
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        if (extremes[i] == NO_SAMPLE) continue;
        vec4 c = classifyTexel(i, extremes[i]);
        c.a = 1.0 - pow(max(1.0 - c.a, 0.0), uVolumes[i].unitStepsPerStep);
        transparency *= 1.0 - c.a;
        colour += c.a * c.rgb;
        alphaSum += c.a;
    }
    return alphaSum > 0.0 ? vec4(colour / alphaSum, 1.0 - transparency) : vec4(0.0);
}
#endif
#endif
