// Ultrasound planes: each intersected analytically (plane coordinates u, v in [0,1] on the
// frame, w = 0 on the plane) and composited at its exact depth inside the march. Gray frames are
// RG16 (value at full bit depth, scan-sector mask in G) through window/level and a colour map;
// colour frames RGBA8 with the mask in alpha (fusion/PlaneTexels.h).
#pragma once
#include "bindings.glsl"

// Depth of a plane hit that the ray misses or has composited (PlaneHits).
const float NO_PLANE_HIT = 1.0e30;

#if NUM_PLANES > 0
PC_SAMPLER(PC_UNIT_PLANE_A) uniform sampler2D uPlaneA[NUM_PLANES];
#ifdef TEMPORAL_BLEND
#ifndef PLANE_BLEND_MASK
#define PLANE_BLEND_MASK 0xffu  /* bit i: plane i blends its two frames */
#endif
PC_SAMPLER(PC_UNIT_PLANE_B) uniform sampler2D uPlaneB[NUM_PLANES];
#endif
// uPlanes[i]: pose, window, opacity, colour map, blend weight (march_params.glsl)
#include "march_params.glsl"

struct PlaneHit { float t; vec2 uv; };

// Parameter and frame coordinates where the ray meets plane i; t < 0 when it misses.
PlaneHit intersectPlane(int i, vec3 o, vec3 d) {
    vec3 po = (uPlanes[i].planeFromWorld * vec4(o, 1.0)).xyz;
    vec3 pd = (uPlanes[i].planeFromWorld * vec4(d, 0.0)).xyz;
    PlaneHit h;
    h.t = -1.0;
    h.uv = vec2(0.0);
    if (abs(pd.z) < 1e-12) return h;
    float t = -po.z / pd.z;
    vec2 uv = po.xy + t * pd.xy;
    if (t > 0.0 && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)))) {
        h.t = t;
        h.uv = uv;
    }
    return h;
}

#include "colour_map.glsl"

// Colour and opacity of plane i at frame coordinates uv. Sampler arrays are indexed through a
// loop with a constant index per iteration, so that the fetch never depends on a per-ray value
// (GLSL 4.50 allows only dynamically uniform sampler indices).
vec4 shadePlane(int i, vec2 uv) {
    vec4 texel = vec4(0.0);
    for (int j = 0; j < NUM_PLANES; ++j) {
        if (j == i) {
            texel = texture(uPlaneA[j], uv);
#ifdef TEMPORAL_BLEND
            if (((PLANE_BLEND_MASK >> uint(j)) & 1u) != 0u) texel = mix(texel, texture(uPlaneB[j], uv), uPlanes[j].blend);
#endif
        }
    }
    if (uPlanes[i].colourMap < 0) return vec4(texel.rgb, texel.a * uPlanes[i].opacity);
    vec3 rgb = colourMap(uPlanes[i].colourMap, clamp(texel.r * uPlanes[i].window.x + uPlanes[i].window.y, 0.0, 1.0));
    return vec4(rgb, texel.g * uPlanes[i].opacity);
}

// The ray's plane hits, kept per plane rather than as a list sorted per ray: a list indexed by
// the per-ray order is dynamically indexed and lives in local memory (spills on NVIDIA). Here
// every index is a loop counter over the constant NUM_PLANES, and the march takes the hits in
// depth order by a running minimum. t is NO_PLANE_HIT where the ray misses the plane or the
// hit has been composited.
struct PlaneHits { float t[NUM_PLANES]; vec2 uv[NUM_PLANES]; };

float nearestPlaneHit(PlaneHits hits) {
    float nearest = NO_PLANE_HIT;
    for (int i = 0; i < NUM_PLANES; ++i) nearest = min(nearest, hits.t[i]);
    return nearest;
}

// Colour of the nearest remaining hit (at `nearest`; the lowest plane index among equal depths,
// as a stable sort orders them), which is then removed.
vec4 takePlaneHit(inout PlaneHits hits, float nearest) {
    vec4 c = vec4(0.0);
    bool taken = false;
    for (int i = 0; i < NUM_PLANES; ++i) {
        if (!taken && hits.t[i] == nearest) {
            c = shadePlane(i, hits.uv[i]);
            hits.t[i] = NO_PLANE_HIT;
            taken = true;
        }
    }
    return c;
}
#endif
