// The fetch-rate ceiling of `bench --ceiling`: each invocation takes SAMPLES trilinear samples
// of an R16 3D texture along a short oblique ray, with no classification and no compositing,
// and writes their mean so that no fetch is optimised away. Neighbouring invocations start on
// neighbouring texels, as neighbouring rays of the march do, so the figure is the texture
// unit's rate on a coherent access pattern: the most a march of one fetch per sample can reach.
// Defines: SAMPLES (fetches per invocation).
#include "bindings.glsl"

layout(local_size_x = PC_TILE_X, local_size_y = PC_TILE_Y) in;
layout(binding = PC_IMAGE_OUTPUT, rgba8) uniform writeonly image2D uOutput;
layout(binding = PC_UNIT_VOLUME_A) uniform sampler3D uVolume;

uniform vec2 uSize;     // pixels
uniform vec3 uStep;  // texture-space step between samples

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(vec2(pixel), uSize))) return;
    vec3 tc = vec3((vec2(pixel) + 0.5) / uSize, 0.25);
    float sum = 0.0;
    for (int k = 0; k < SAMPLES; ++k) sum += texture(uVolume, tc + float(k) * uStep).r;
    imageStore(uOutput, pixel, vec4(vec3(sum / float(SAMPLES)), 1.0));
}
