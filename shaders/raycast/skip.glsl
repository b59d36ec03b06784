// Empty-space skipping: each volume's bricks of voxels (fusion::BrickGrid::brickShape, about 8 mm
// a side) carry an occupancy under the current transfer function (fusion::BrickGrid, every frame
// stacked along z of one R8 texture). Where no volume has an occupied brick at the ray's
// position, the march leaps to the first sample past the nearest brick exit, keeping the samples
// of the full march's lattice, so the picture changes only where a transparent brick is skipped.
// Bricks lie between voxel centres (brick coordinate = (tc * dims - 0.5) / brick voxels), so
// a trilinear sample in a brick reads only the voxels its min/max range covers; the first and
// last bricks along an axis reach to the texture's edge.
#pragma once
#include "bindings.glsl"

#if defined(SKIP_EMPTY) && NUM_VOLUMES > 0
PC_SAMPLER(PC_UNIT_OCCUPANCY) uniform sampler3D uOccupancy[NUM_VOLUMES];
// uVolumes[i] (march_params.glsl): brick scale and offset, brick counts, the frames' z offsets in
// the occupancy stack, and the texture-coordinate box around the occupied bricks of frames a and
// b (GpuScene::occupiedBox).
#include "march_params.glsl"

// The part of volume i's span inside the box around its occupied bricks: the march leaps from
// outside straight to it, with one brick look-up per ray instead of one per empty brick.
vec2 occupiedSpan(int i, VolumeRay ray) {
    vec3 inv = 1.0 / ray.dir;
    vec3 a = (uVolumes[i].occupiedLo - ray.origin) * inv, b = (uVolumes[i].occupiedHi - ray.origin) * inv;
    vec3 lo = min(a, b), hi = max(a, b);
    return vec2(max(ray.span.x, max(lo.x, max(lo.y, lo.z))), min(ray.span.y, min(hi.x, min(hi.y, hi.z))));
}

// Parameter where the ray leaves the axis-aligned box [lo, hi] it is inside of.
float boxExit(vec3 o, vec3 d, vec3 lo, vec3 hi) {
    vec3 far = mix(lo, hi, greaterThan(d, vec3(0.0)));
    vec3 t = (far - o) / d;  // +-inf on axes the ray runs parallel to
    t = mix(t, vec3(1.0e30), equal(d, vec3(0.0)));
    return min(t.x, min(t.y, t.z));
}

// Whether any volume's brick at parameter t is occupied, which ones (bit i: volume i), and
// where that stops being known: the nearest exit of a current brick, or the entry into a
// volume's occupied box the ray has not reached yet. Until then a volume whose bit is clear
// classifies as transparent wherever the ray is, so the march need not sample it: in a fused
// scene the MR is not fetched inside the ultrasound's cone where its own bricks are empty, nor
// the ultrasound where only the MR is occupied.
bool occupiedAt(VolumeRay rays[NUM_VOLUMES], float t, out float known, out uint occupiedVolumes) {
    occupiedVolumes = 0u;
    known = 1.0e30;
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        vec2 span = rays[i].occupied;
        if (span.x >= span.y) continue;  // the ray misses volume i's occupied bricks
        if (t < span.x) {
            known = min(known, span.x);
            continue;
        }
        if (t > span.y) continue;
        vec3 c = (rays[i].origin + t * rays[i].dir) * uVolumes[i].brickScale - uVolumes[i].brickOffset;
        ivec3 b = clamp(ivec3(floor(c)), ivec3(0), uVolumes[i].bricks - 1);
        vec3 lo = mix(vec3(b), vec3(-1.0e30), equal(b, ivec3(0)));
        vec3 hi = mix(vec3(b + 1), vec3(1.0e30), equal(b, uVolumes[i].bricks - 1));
        known = min(known, t + boxExit(c, rays[i].dir * uVolumes[i].brickScale, lo, hi));
        bool occupied = texelFetch(uOccupancy[i], ivec3(b.x, b.y, b.z + uVolumes[i].occupancyZ.x), 0).r > 0.0;
#ifdef TEMPORAL_BLEND
        if (((VOLUME_BLEND_MASK >> uint(i)) & 1u) != 0u) occupied = occupied || texelFetch(uOccupancy[i], ivec3(b.x, b.y, b.z + uVolumes[i].occupancyZ.y), 0).r > 0.0;
#endif
        if (occupied) occupiedVolumes |= 1u << uint(i);
    }
    return occupiedVolumes != 0u;
}
#endif
