// One colour over a rectangle of the output image (the gaps between a layout's views, an empty
// view): a compute pass, so that a layout never leaves the compute pipeline for a clear, which
// datacenter GPUs run on their few graphics-capable units (docs/PERFORMANCE.md).
#include "bindings.glsl"

layout(local_size_x = PC_TILE_X, local_size_y = PC_TILE_Y) in;
layout(binding = PC_IMAGE_OUTPUT, rgba8) uniform writeonly image2D uOutput;

uniform ivec2 uViewport;        // size of the rectangle in pixels
uniform ivec2 uViewportOrigin;  // its lower-left pixel in the output image
uniform vec4 uColour;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, uViewport))) return;
    imageStore(uOutput, uViewportOrigin + pixel, uColour);
}
