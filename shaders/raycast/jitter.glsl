// Seeded per-pixel jitter of the first sample (Wang hash); the CPU reference uses the same.
#pragma once
#include "march_params.glsl"

float jitterOffset(uvec2 pixel, uint seed) {
    uint h = pixel.x * 1973u + pixel.y * 9277u + seed * 26699u;
    h = (h ^ 61u) ^ (h >> 16);
    h *= 9u;
    h = h ^ (h >> 4);
    h *= 0x27d4eb2du;
    h = h ^ (h >> 15);
    return float(h >> 8) * (1.0 / 16777216.0);
}

// Where, in units of the step, the ray's first lattice sample lies: jittered per pixel (JITTER),
// else midway.
float firstSampleOffset(uvec2 pixel) {
#ifdef JITTER
    return jitterOffset(pixel, uJitterSeed);
#else
    return 0.5;
#endif
}
