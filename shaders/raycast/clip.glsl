// Clip planes (keep dot(n, x) + d >= 0) and crop boxes (fusion/Clipping.h holds the same tests
// for the CPU): the scene's apply to every modality and cut the ray's parameter interval; each
// layer's own (LAYER_CLIP_PLANES, LAYER_CROP) cut only that layer: a volume's interval, or a
// plane's hit. Layer index: volume i of the frame is i, plane j is PC_MAX_VOLUMES + j.
#pragma once
#include "bindings.glsl"
#ifndef LAYER_CLIP_PLANES
#define LAYER_CLIP_PLANES 0
#endif

// Their planes and boxes: uClipPlanes, uCropLo/Hi, uLayerClips, uLayerCrops (march_params.glsl).
#include "march_params.glsl"

void clipByPlane(vec4 plane, vec3 o, vec3 d, inout float t0, inout float t1) {
    float s = dot(plane.xyz, o) + plane.w;
    float r = dot(plane.xyz, d);
    if (abs(r) < 1e-12) {
        if (s < 0.0) t1 = -1.0e30;
    } else if (r > 0.0) {
        t0 = max(t0, -s / r);
    } else {
        t1 = min(t1, -s / r);
    }
}

void clipByBox(vec3 lo, vec3 hi, vec3 o, vec3 d, inout float t0, inout float t1) {
    vec3 inv = 1.0 / d;
    vec3 a = (lo - o) * inv, b = (hi - o) * inv;
    vec3 l = min(a, b), h = max(a, b);
    t0 = max(t0, max(l.x, max(l.y, l.z)));
    t1 = min(t1, min(h.x, min(h.y, h.z)));
}

// Narrows [t0, t1] to the part of the ray o + t d that survives the scene's clipping.
void clipInterval(vec3 o, vec3 d, inout float t0, inout float t1) {
#if NUM_CLIP_PLANES > 0
    for (int i = 0; i < NUM_CLIP_PLANES; ++i) clipByPlane(uClipPlanes[i], o, d, t0, t1);
#endif
#ifdef CROP_BOX
    clipByBox(uCropLo, uCropHi, o, d, t0, t1);
#endif
}

// The same for one layer's own clipping.
void clipLayerInterval(int layer, vec3 o, vec3 d, inout float t0, inout float t1) {
#if LAYER_CLIP_PLANES > 0
    for (int i = 0; i < LAYER_CLIP_PLANES; ++i)
        if (uLayerClips[i].owner == layer) clipByPlane(uLayerClips[i].plane, o, d, t0, t1);
#endif
#ifdef LAYER_CROP
    clipByBox(uLayerCrops[layer].lo, uLayerCrops[layer].hi, o, d, t0, t1);
#endif
}

bool survivesClipping(vec3 x) {
#if NUM_CLIP_PLANES > 0
    for (int i = 0; i < NUM_CLIP_PLANES; ++i)
        if (dot(uClipPlanes[i].xyz, x) + uClipPlanes[i].w < 0.0) return false;
#endif
#ifdef CROP_BOX
    if (any(lessThan(x, uCropLo)) || any(greaterThan(x, uCropHi))) return false;
#endif
    return true;
}

// Whether the point x of ultrasound plane `plane` survives the scene's and the plane's clipping.
bool survivesPlaneClipping(int plane, vec3 x) {
    if (!survivesClipping(x)) return false;
    int layer = PC_MAX_VOLUMES + plane;
#if LAYER_CLIP_PLANES > 0
    for (int i = 0; i < LAYER_CLIP_PLANES; ++i)
        if (uLayerClips[i].owner == layer && dot(uLayerClips[i].plane.xyz, x) + uLayerClips[i].plane.w < 0.0) return false;
#endif
#ifdef LAYER_CROP
    if (any(lessThan(x, uLayerCrops[layer].lo)) || any(greaterThan(x, uLayerCrops[layer].hi))) return false;
#endif
    return true;
}
