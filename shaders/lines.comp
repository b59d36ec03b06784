// Coloured line segments drawn over a view rectangle that another pass has filled (the cursor
// marker over the 3D view): a compute pass over the rectangle's tiles that writes only the
// pixels on a line and leaves every other pixel as it is. Segments are in the view's top-down
// pixel coordinates, as fusion::PixelSegment.
#include "bindings.glsl"

layout(local_size_x = PC_TILE_X, local_size_y = PC_TILE_Y) in;
layout(binding = PC_IMAGE_OUTPUT, rgba8) uniform writeonly image2D uOutput;

uniform ivec2 uViewport;        // size of the view in pixels
uniform ivec2 uViewportOrigin;  // its lower-left pixel in the output image
uniform int uLineCount;
uniform vec4 uLines[PC_MAX_VIEW_LINES];  // a.xy, b.xy
uniform vec3 uLineColours[PC_MAX_VIEW_LINES];
uniform float uLineHalfWidth;

float segmentDistance(vec2 p, vec4 s) {
    vec2 a = s.xy, ab = s.zw - s.xy;
    float len2 = dot(ab, ab);
    float t = len2 > 0.0 ? clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return length(p - (a + t * ab));
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, uViewport))) return;
    vec2 centre = vec2(float(pixel.x) + 0.5, float(uViewport.y - pixel.y) - 0.5);
    int hit = -1;
    for (int k = 0; k < uLineCount; ++k)
        if (segmentDistance(centre, uLines[k]) <= uLineHalfWidth) hit = k;
    if (hit >= 0) imageStore(uOutput, uViewportOrigin + pixel, vec4(uLineColours[hit], 1.0));
}
