// Volume modalities: each entered through its own texture-from-world matrix, sampled
// trilinearly from the texture of its current frame (blended with the next frame when
// TEMPORAL_BLEND), classified by its row of the transfer-function texture, whose opacity is
// baked for the step length. Overlapping samples combine by OVERLAP_MAX (most opaque wins) or, by
// default, as independent absorbers with opacity-weighted colour.
#pragma once
#include "bindings.glsl"

#if NUM_VOLUMES > 0
layout(binding = PC_UNIT_VOLUME_A) uniform sampler3D uVolumeA[NUM_VOLUMES];
#ifdef TEMPORAL_BLEND
#ifndef VOLUME_BLEND_MASK
#define VOLUME_BLEND_MASK 0xffu  /* bit i: volume i blends its two frames */
#endif
layout(binding = PC_UNIT_VOLUME_B) uniform sampler3D uVolumeB[NUM_VOLUMES];
uniform float uVolumeBlend[NUM_VOLUMES];
#endif
layout(binding = PC_UNIT_TRANSFER) uniform sampler2D uTransfer;
uniform mat4 uTextureFromWorld[NUM_VOLUMES];
uniform vec2 uTfFromTexel[NUM_VOLUMES];  // transfer coordinate = texel * x + y
uniform float uTransferRow[NUM_VOLUMES];  // texture row of the layer's transfer function

// Per-ray: each volume's texture coordinate at t = 0 and its change per mm.
struct VolumeRay { vec3 origin; vec3 dir; };

// Entry and exit of the ray o + t d through volume i's [0,1]^3 texture box.
vec2 volumeInterval(int i, vec3 o, vec3 d, out VolumeRay ray) {
    ray.origin = (uTextureFromWorld[i] * vec4(o, 1.0)).xyz;
    ray.dir = (uTextureFromWorld[i] * vec4(d, 0.0)).xyz;
    vec3 inv = 1.0 / ray.dir;
    vec3 a = (vec3(0.0) - ray.origin) * inv, b = (vec3(1.0) - ray.origin) * inv;
    vec3 lo = min(a, b), hi = max(a, b);
    return vec2(max(lo.x, max(lo.y, lo.z)), min(hi.x, min(hi.y, hi.z)));
}

vec4 classifyVolume(int i, vec3 tc) {
    float texel = texture(uVolumeA[i], tc).r;
#ifdef TEMPORAL_BLEND
    if (((VOLUME_BLEND_MASK >> uint(i)) & 1u) != 0u) texel = mix(texel, texture(uVolumeB[i], tc).r, uVolumeBlend[i]);
#endif
    float u = clamp(texel * uTfFromTexel[i].x + uTfFromTexel[i].y, 0.0, 1.0);
    vec2 at = vec2((u * float(PC_TF_SIZE - 1) + 0.5) / float(PC_TF_SIZE), uTransferRow[i]);
    // Opacity is already scaled by the layer's opacity and corrected for the step
    // (TransferFunction::marchTable): no pow() per sample.
    return texture(uTransfer, at);
}

// The combined sample of every volume at parameter t (premultiplied colour not applied yet).
vec4 sampleVolumes(VolumeRay rays[NUM_VOLUMES], float t) {
#ifdef OVERLAP_MAX
    vec4 best = vec4(0.0);
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        vec3 tc = rays[i].origin + t * rays[i].dir;
        if (all(greaterThanEqual(tc, vec3(0.0))) && all(lessThanEqual(tc, vec3(1.0)))) {
            vec4 c = classifyVolume(i, tc);
            if (c.a > best.a) best = c;
        }
    }
    return best;
#else
    float transparency = 1.0;
    vec3 colour = vec3(0.0);
    float alphaSum = 0.0;
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        vec3 tc = rays[i].origin + t * rays[i].dir;
        if (all(greaterThanEqual(tc, vec3(0.0))) && all(lessThanEqual(tc, vec3(1.0)))) {
            vec4 c = classifyVolume(i, tc);
            transparency *= 1.0 - c.a;
            colour += c.a * c.rgb;
            alphaSum += c.a;
        }
    }
    return alphaSum > 0.0 ? vec4(colour / alphaSum, 1.0 - transparency) : vec4(0.0);
#endif
}
#endif
