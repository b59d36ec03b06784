// Clip planes (keep dot(n, x) + d >= 0) and the crop box, applied to every modality: they cut
// the ray's parameter interval, and a plane hit is dropped when its point is cut away.
#pragma once

#if NUM_CLIP_PLANES > 0
uniform vec4 uClipPlanes[NUM_CLIP_PLANES];
#endif
#ifdef CROP_BOX
uniform vec3 uCropLo;
uniform vec3 uCropHi;
#endif

// Narrows [t0, t1] to the part of the ray o + t d that survives clipping.
void clipInterval(vec3 o, vec3 d, inout float t0, inout float t1) {
#if NUM_CLIP_PLANES > 0
    for (int i = 0; i < NUM_CLIP_PLANES; ++i) {
        float s = dot(uClipPlanes[i].xyz, o) + uClipPlanes[i].w;
        float r = dot(uClipPlanes[i].xyz, d);
        if (abs(r) < 1e-12) {
            if (s < 0.0) t1 = -1.0e30;
        } else if (r > 0.0) {
            t0 = max(t0, -s / r);
        } else {
            t1 = min(t1, -s / r);
        }
    }
#endif
#ifdef CROP_BOX
    vec3 inv = 1.0 / d;
    vec3 a = (uCropLo - o) * inv, b = (uCropHi - o) * inv;
    vec3 lo = min(a, b), hi = max(a, b);
    t0 = max(t0, max(lo.x, max(lo.y, lo.z)));
    t1 = min(t1, min(hi.x, min(hi.y, hi.z)));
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
