// Blinn-Phong gradient shading with a headlight (a directional light along the view direction,
// two-sided: a boundary is lit from whichever side the ray meets it). The gradient is central
// differences one voxel apart in texture space, taken into world space by the transpose of the
// volume's texture-from-world matrix (the inverse-transpose of world-from-texture), so normals
// are right for anisotropic and oblique grids. The CPU reference (render/reference) does the same.
#include "bindings.glsl"
#pragma once

#ifdef SHADING_MASK
// uLightDirection; uVolumes[i]: gradientDelta, gradientFromDifferences, shading (march_params.glsl)
#include "march_params.glsl"

float volumeTexel(int i, vec3 tc);

vec3 headlightHalfway(vec3 rayDir) { return normalize(uLightDirection - rayDir); }

vec3 shadeSample(int i, vec3 tc, vec3 rgb, vec3 halfway) {
    vec3 h = uVolumes[i].gradientDelta;
    vec3 differences = vec3(volumeTexel(i, tc + vec3(h.x, 0.0, 0.0)) - volumeTexel(i, tc - vec3(h.x, 0.0, 0.0)),
                            volumeTexel(i, tc + vec3(0.0, h.y, 0.0)) - volumeTexel(i, tc - vec3(0.0, h.y, 0.0)),
                            volumeTexel(i, tc + vec3(0.0, 0.0, h.z)) - volumeTexel(i, tc - vec3(0.0, 0.0, h.z)));
    vec3 g = mat3(uVolumes[i].gradientFromDifferences) * differences;
    float magnitude = length(g);
    if (magnitude < 1.0e-6) return rgb;
    vec3 n = g / magnitude;
    vec4 k = uVolumes[i].shading;
    float diffuse = abs(dot(n, uLightDirection));
    float specular = pow(abs(dot(n, halfway)), k.w);
    // Lit as much as the sample is a surface: noise in a homogeneous region (a blood pool) has
    // no meaningful normal and keeps its colour; a boundary (|g| >= PC_SURFACE_GRADIENT) is fully lit.
    return mix(rgb, rgb * (k.x + k.y * diffuse) + k.z * specular, min(magnitude / PC_SURFACE_GRADIENT, 1.0));
}
#else
vec3 headlightHalfway(vec3 rayDir) { return vec3(0.0); }
#endif
