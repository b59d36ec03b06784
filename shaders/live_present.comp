// The live benchmark's "present": the newest live frame drawn into an RGBA8 picture the size of
// the frame, as a display's 2D view draws it (a 3D frame: its middle slice). A real read of every
// texel the view shows, so that the GPU cannot present before the upload it depends on.
#include "bindings.glsl"

layout(local_size_x = PC_TILE_X, local_size_y = PC_TILE_Y) in;
layout(binding = PC_IMAGE_OUTPUT, rgba8) uniform writeonly image2D uOutput;
#ifdef LIVE_3D
layout(binding = PC_UNIT_PLANE_A) uniform sampler3D uFrame;
#else
layout(binding = PC_UNIT_PLANE_A) uniform sampler2D uFrame;
#endif

uniform ivec2 uViewport;  // the picture's size in pixels

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, uViewport))) return;
    vec2 uv = (vec2(pixel) + 0.5) / vec2(uViewport);
#ifdef LIVE_3D
    float v = texture(uFrame, vec3(uv, 0.5)).r;
#else
    float v = texture(uFrame, uv).r;
#endif
    imageStore(uOutput, pixel, vec4(v, v, v, 1.0));
}
