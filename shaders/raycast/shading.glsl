// Blinn-Phong gradient shading with a headlight (a directional light along the view direction,
// two-sided: a boundary is lit from whichever side the ray meets it). The gradient is central
// differences one voxel apart in texture space, taken into world space by the transpose of the
// volume's texture-from-world matrix (the inverse-transpose of world-from-texture), so normals
// are right for anisotropic and oblique grids. The CPU reference (render/reference) does the same.
#include "bindings.glsl"
#pragma once

#ifdef SHADING_MASK
uniform vec3 uLightDirection;                 // unit, world, towards the light (the eye)
uniform vec3 uGradientDelta[NUM_VOLUMES];     // one voxel per axis in texture coordinates
uniform mat3 uGradientFromDifferences[NUM_VOLUMES];  // world gradient (transfer units/mm) = M * differences
uniform vec4 uShading[NUM_VOLUMES];           // ambient, diffuse, specular, shininess

float volumeTexel(int i, vec3 tc);

vec3 headlightHalfway(vec3 rayDir) { return normalize(uLightDirection - rayDir); }

vec3 shadeSample(int i, vec3 tc, vec3 rgb, vec3 halfway) {
    vec3 h = uGradientDelta[i];
    vec3 differences = vec3(volumeTexel(i, tc + vec3(h.x, 0.0, 0.0)) - volumeTexel(i, tc - vec3(h.x, 0.0, 0.0)),
                            volumeTexel(i, tc + vec3(0.0, h.y, 0.0)) - volumeTexel(i, tc - vec3(0.0, h.y, 0.0)),
                            volumeTexel(i, tc + vec3(0.0, 0.0, h.z)) - volumeTexel(i, tc - vec3(0.0, 0.0, h.z)));
    vec3 g = uGradientFromDifferences[i] * differences;
    float magnitude = length(g);
    if (magnitude < 1.0e-6) return rgb;
    vec3 n = g / magnitude;
    vec4 k = uShading[i];
    float diffuse = abs(dot(n, uLightDirection));
    float specular = pow(abs(dot(n, halfway)), k.w);
    // Lit as much as the sample is a surface: noise in a homogeneous region (a blood pool) has
    // no meaningful normal and keeps its colour; a boundary (|g| >= PC_SURFACE_GRADIENT) is fully lit.
    return mix(rgb, rgb * (k.x + k.y * diffuse) + k.z * specular, min(magnitude / PC_SURFACE_GRADIENT, 1.0));
}
#else
vec3 headlightHalfway(vec3 rayDir) { return vec3(0.0); }
#endif
