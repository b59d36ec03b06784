// The march's segments: what each feature does at each stage of a ray, called in order by the
// skeleton in raycast.comp's main(). A ray carries its state in one March value; each feature
// keeps its part under its own #if, here and in the feature's file (raycast/volumes.glsl,
// planes.glsl, skip.glsl, clip.glsl, jitter.glsl). A new feature adds its fields and its lines
// to the segments it takes part in; main() does not change.
#pragma once
#include "bindings.glsl"
#include "march_params.glsl"

#ifdef COUNT_SAMPLES
#define PC_COUNT(statement) statement;
#else
#define PC_COUNT(statement)
#endif

struct March {
    vec4 acc;  // premultiplied colour and opacity composited so far, front to back
#if NUM_VOLUMES > 0
    VolumeRay rays[NUM_VOLUMES];
    uvec2 volumeWork;       // volumes inside, volumes fetched (sampleVolumes)
    uint occupiedVolumes;   // the volumes occupied where the ray is (SKIP_EMPTY; else all)
#endif
#if defined(SKIP_EMPTY) && NUM_VOLUMES > 0
    float occupiedUntil;    // samples before this parameter lie in occupied bricks
#endif
#if NUM_PLANES > 0
    PlaneHits planeHits;
    float nextHit;          // depth of the nearest plane not composited yet
#endif
#ifdef PROJECTION
    float extremes[NUM_VOLUMES];
#endif
#ifdef COUNT_SAMPLES
    uint samples, visible, visits;
#endif
};

// One lattice sample of the volumes at t, not composited yet: its colour and the work it took.
// `paired`: a second sample fetched with the first (PAIRED_STEPS) that the march composites.
struct VolumeSample {
    vec4 colour;
    uvec2 work;
    float t;
    bool paired;
};

// Above any opacity a ray reaches: plane hits between samples composite without an early stop.
const float NEVER_OPAQUE = 2.0;

void compositeUnder(inout vec4 acc, vec4 c) {
    float w = (1.0 - acc.a) * c.a;
    acc.rgb += w * c.rgb;
    acc.a += w;
}

// Start: the ray meets every layer; returns [t0, t1], spanning each volume's interval and each
// plane hit, cut by the scene's clipping.
vec2 enterLayers(inout March m, vec3 eye, vec3 dir) {
    m.acc = vec4(0.0);
    float t0 = 1.0e30, t1 = -1.0e30;
#if NUM_VOLUMES > 0
    m.volumeWork = uvec2(0u);
    m.occupiedVolumes = ALL_VOLUMES;
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        vec2 span = volumeInterval(i, eye, dir, m.rays[i]);
#ifdef SKIP_EMPTY
        m.rays[i].occupied = occupiedSpan(i, m.rays[i]);
#endif
        if (span.x < span.y) {
            t0 = min(t0, span.x);
            t1 = max(t1, span.y);
        }
    }
#endif
#if defined(SKIP_EMPTY) && NUM_VOLUMES > 0
    m.occupiedUntil = -1.0;
#endif
#if NUM_PLANES > 0
    for (int i = 0; i < NUM_PLANES; ++i) {
        PlaneHit h = intersectPlane(i, eye, dir);
        bool hit = h.t > 0.0 && survivesPlaneClipping(i, eye + h.t * dir);
        m.planeHits.t[i] = hit ? h.t : NO_PLANE_HIT;
        m.planeHits.uv[i] = h.uv;
        if (hit) {
            t0 = min(t0, h.t);
            t1 = max(t1, h.t);
        }
    }
    m.nextHit = nearestPlaneHit(m.planeHits);
#endif
#ifdef PROJECTION
    startProjection(m.extremes);
#endif
    PC_COUNT(m.samples = 0u)
    PC_COUNT(m.visible = 0u)
    PC_COUNT(m.visits = 0u)
    t0 = max(t0, 0.0);
    clipInterval(eye, dir, t0, t1);
    return vec2(t0, t1);
}

// The one place planes composite: the hits not composited yet, nearest first, at depths up to
// `until`, while the ray stays below `opaque`.
void compositePlanes(inout March m, float until, float opaque) {
#if NUM_PLANES > 0
    while (m.acc.a < opaque && m.nextHit < NO_PLANE_HIT && m.nextHit <= until) {
        compositeUnder(m.acc, takePlaneHit(m.planeHits, m.nextHit));
        m.nextHit = nearestPlaneHit(m.planeHits);
    }
#endif
}

// SKIP_EMPTY: whether lattice sample k (at t) lies where no volume's brick is occupied. The
// march then leaps: k moves to the last lattice sample before the next occupied brick (the
// loop's ++k takes the first one past it), or past the ray's end.
bool inEmptySpace(inout March m, float t, vec2 span, float offset, int steps, inout int k) {
#if defined(SKIP_EMPTY) && NUM_VOLUMES > 0
    if (t < m.occupiedUntil) return false;
    PC_COUNT(++m.visits)
    float known;
    if (occupiedAt(m.rays, t, known, m.occupiedVolumes)) {
        m.occupiedUntil = known;
        return false;
    }
    k = known > span.y ? steps : max(k, int(ceil((known - span.x) / uStep - offset)) - 1);
    return true;
#else
    return false;
#endif
}

// The volumes at t: their combined sample, or for a projection (MIP / MinIP) their extremes
// kept and nothing to composite.
VolumeSample sampleAt(inout March m, float t) {
    VolumeSample s = VolumeSample(vec4(0.0), uvec2(0u), t, false);
#if NUM_VOLUMES > 0
#ifdef PROJECTION
    projectVolumes(m.rays, t, m.extremes);
#else
    s.colour = sampleVolumes(m.rays, t, m.occupiedVolumes, s.work);
#endif
#endif
    return s;
}

// PAIRED_STEPS: the next lattice sample too, fetched before this one is composited: the march
// is bound by each ray's chain of dependent fetches (texel, then its transfer-function entry),
// and two independent chains a step halve its length. Paired only where the next step lies in
// the same occupied run (the same candidate volumes); otherwise it is fetched and dropped. The
// composite order, and so the picture, is unchanged.
VolumeSample nextSample(inout March m, int k, vec2 span, float offset, int steps) {
    VolumeSample s = VolumeSample(vec4(0.0), uvec2(0u), 0.0, false);
#if defined(PAIRED_STEPS) && NUM_VOLUMES > 0 && !defined(PROJECTION)
    s.t = span.x + (float(k + 1) + offset) * uStep;
    s.paired = k + 1 < steps && s.t <= span.y;
#ifdef SKIP_EMPTY
    s.paired = s.paired && s.t < m.occupiedUntil;
#endif
    s.colour = sampleVolumes(m.rays, s.t, m.occupiedVolumes, s.work);
#endif
    return s;
}

// Composites a volume sample under the ray, and counts it.
void compositeSample(inout March m, VolumeSample s) {
#if NUM_VOLUMES > 0
#ifndef PROJECTION
    compositeUnder(m.acc, s.colour);
    m.volumeWork += s.work;
    PC_COUNT(if (s.colour.a > 0.0) ++m.visible)
#endif
    PC_COUNT(++m.samples)
#endif
}

// The lattice samples of [span.x, span.y], front to back, with the planes between them; stops
// once the ray is opaque enough.
void marchSpan(inout March m, ivec2 pixel, vec2 span) {
    float offset = firstSampleOffset(uvec2(pixel));
    int steps = min(int(ceil((span.y - span.x) / uStep)), uMaxSteps);
    for (int k = 0; k < steps; ++k) {
        float t = span.x + (float(k) + offset) * uStep;
        if (t > span.y) break;
        if (inEmptySpace(m, t, span, offset, steps, k)) continue;
        compositePlanes(m, t, NEVER_OPAQUE);
        VolumeSample here = sampleAt(m, t);
        VolumeSample next = nextSample(m, k, span, offset, steps);
        compositeSample(m, here);
        if (m.acc.a >= uTermination) break;
        if (next.paired) {
            ++k;
            compositePlanes(m, next.t, NEVER_OPAQUE);
            compositeSample(m, next);
            if (m.acc.a >= uTermination) break;
        }
    }
}

// End: what lies behind the last sample (planes; a projection's one sample), over the background.
vec4 leaveLayers(inout March m) {
    compositePlanes(m, NO_PLANE_HIT, uTermination);
#ifdef PROJECTION
    compositeUnder(m.acc, projectedSample(m.extremes));
#endif
    return vec4(m.acc.rgb + (1.0 - m.acc.a) * uBackground, 1.0);
}
