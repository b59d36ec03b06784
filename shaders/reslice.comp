// The slice and plane views, as a compute shader over screen tiles like the ray march: one
// invocation per pixel finds the pixel's world point on the view's slice geometry
// (fusion::SliceGeometry), samples every visible volume there trilinearly from the resident
// texture of its current frame (blended with the next one when TEMPORAL_BLEND), applies the
// layer's window and colour map in float, composites the layers bottom-up by their overlay
// modes (fusion/Overlay.h), puts the plane of a `plane:N` view over them (PLANE_OVERLAY),
// draws the crosshair and intersection lines, and writes the pixel at the view's origin.
// Variants by prepended defines: NUM_VOLUMES, VOLUME_MODES (one OverlayMode per volume, so the
// mode branches fold at compile time), PLANE_OVERLAY with PLANE_MODE, TEMPORAL_BLEND.
// The CPU reference is render/reference/CpuReslice.cpp.
#include "bindings.glsl"

layout(local_size_x = PC_TILE_X, local_size_y = PC_TILE_Y) in;
layout(binding = PC_IMAGE_OUTPUT, rgba8) uniform writeonly image2D uOutput;

#define MODE_BLEND 0
#define MODE_CHECKER 1
#define MODE_FUSION 2
#define MODE_EDGES 3
#define MODE_SWIPE 4
#define MODE_FLICKER 5

uniform ivec2 uViewport;        // size of the view in pixels
uniform ivec2 uViewportOrigin;  // its lower-left pixel in the output image
uniform vec3 uCorner;           // world point of the view's top-left corner
uniform vec3 uStepRight;        // world step per pixel to the right
uniform vec3 uStepDown;         // world step per pixel downwards
uniform float uMmPerPixel;
uniform vec3 uBackground;
uniform int uLineCount;
uniform vec4 uLines[PC_MAX_VIEW_LINES];        // a.xy, b.xy in top-down view pixels
uniform vec3 uLineColours[PC_MAX_VIEW_LINES];
uniform float uLineHalfWidth;

#include "colour_map.glsl"

float luminance(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

// A layer of colour `c` and gray `g` (coverage `cover`, opacity `opacity`) over `below`.
// `edge` is the layer's edge strength (MODE_EDGES only), `param` the mode's parameter.
vec3 overlay(int mode, vec3 below, vec3 c, float cover, float opacity, int map, float edge, float param,
             vec2 pixelCentre, float g) {
    if (mode == MODE_CHECKER) {
        vec2 mm = pixelCentre * uMmPerPixel;
        int k = int(floor(mm.x / param)) + int(floor(mm.y / param));
        return (k & 1) == 0 ? mix(below, c, cover) : below;
    }
    if (mode == MODE_FUSION) {
        // Weighted by the layer's own gray: dark ultrasound (blood) lets the MR through.
        vec3 tint = colourMap(map == PC_COLOUR_MAP_GRAY ? PC_COLOUR_MAP_HOT : map, g);
        return mix(vec3(luminance(below)), tint, cover * opacity * g);
    }
    if (mode == MODE_EDGES) return mix(below, colourMap(map == PC_COLOUR_MAP_GRAY ? PC_COLOUR_MAP_HOT : map, 0.75), cover * opacity * edge);
    if (mode == MODE_SWIPE) return pixelCentre.x < param * float(uViewport.x) ? mix(below, c, cover) : below;
    if (mode == MODE_FLICKER) return param > 0.5 ? mix(below, c, cover) : below;
    return mix(below, c, cover * opacity);
}

#if NUM_VOLUMES > 0
PC_SAMPLER(PC_UNIT_VOLUME_A) uniform sampler3D uVolumeA[NUM_VOLUMES];
#ifdef TEMPORAL_BLEND
PC_SAMPLER(PC_UNIT_VOLUME_B) uniform sampler3D uVolumeB[NUM_VOLUMES];
uniform float uVolumeBlend[NUM_VOLUMES];
#endif
uniform mat4 uTextureFromWorld[NUM_VOLUMES];
uniform vec2 uVolumeWindow[NUM_VOLUMES];  // gray = texel * x + y, before clamping
uniform int uVolumeColourMap[NUM_VOLUMES];
uniform float uVolumeOpacity[NUM_VOLUMES];
uniform float uVolumeParam[NUM_VOLUMES];
const int kVolumeMode[NUM_VOLUMES] = int[NUM_VOLUMES](VOLUME_MODES);

// Windowed gray of volume i at a world point; false outside its grid.
bool volumeGray(int i, vec3 world, out float g) {
    vec3 tc = (uTextureFromWorld[i] * vec4(world, 1.0)).xyz;
    if (any(lessThan(tc, vec3(0.0))) || any(greaterThan(tc, vec3(1.0)))) return false;
    float texel = texture(uVolumeA[i], tc).r;
#ifdef TEMPORAL_BLEND
    texel = mix(texel, texture(uVolumeB[i], tc).r, uVolumeBlend[i]);
#endif
    g = clamp(texel * uVolumeWindow[i].x + uVolumeWindow[i].y, 0.0, 1.0);
    return true;
}
#endif

#ifdef PLANE_OVERLAY
PC_SAMPLER(PC_UNIT_PLANE_A) uniform sampler2D uPlaneA;
#ifdef TEMPORAL_BLEND
PC_SAMPLER(PC_UNIT_PLANE_B) uniform sampler2D uPlaneB;
uniform float uPlaneBlend;
#endif
uniform mat4 uPlaneFromWorld;
uniform vec2 uPlaneWindow;  // gray' = gray * x + y
uniform int uPlaneColourMap;  // -1 colour frame
uniform float uPlaneOpacity;
uniform float uPlaneParam;

// Colour, gray and coverage (the sector mask) of the plane at a world point. Gray frames are
// RG16 (value, mask; fusion/PlaneTexels.h) and come back as (value, value, value, mask), colour
// frames RGBA8 with the mask in alpha.
vec4 planeTexel(vec3 world) {
    vec2 uv = (uPlaneFromWorld * vec4(world, 1.0)).xy;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return vec4(0.0);
    vec4 t = texture(uPlaneA, uv);
#ifdef TEMPORAL_BLEND
    t = mix(t, texture(uPlaneB, uv), uPlaneBlend);
#endif
    return uPlaneColourMap >= 0 ? vec4(t.rrr, t.g) : t;
}
float planeGray(vec4 t) {
    return uPlaneColourMap >= 0 ? clamp(t.r * uPlaneWindow.x + uPlaneWindow.y, 0.0, 1.0) : luminance(t.rgb);
}
#endif

float segmentDistance(vec2 p, vec4 s) {
    vec2 a = s.xy, ab = s.zw - s.xy;
    float len2 = dot(ab, ab);
    float t = len2 > 0.0 ? clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return length(p - (a + t * ab));
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, uViewport))) return;
    // Top-down pixel centre, as fusion::SliceGeometry counts pixels.
    vec2 centre = vec2(float(pixel.x) + 0.5, float(uViewport.y - pixel.y) - 0.5);
    vec3 world = uCorner + centre.x * uStepRight + centre.y * uStepDown;
    vec3 colour = uBackground;
#if NUM_VOLUMES > 0
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        float g;
        if (!volumeGray(i, world, g)) continue;
        vec3 c = colourMap(uVolumeColourMap[i], g);
        float edge = 0.0;
        if (kVolumeMode[i] == MODE_EDGES) {
            // A neighbour outside the grid counts as equal (out parameters are undefined
            // when volumeGray returns early).
            float gr, gd;
            if (!volumeGray(i, world + uStepRight, gr)) gr = g;
            if (!volumeGray(i, world + uStepDown, gd)) gd = g;
            edge = clamp(4.0 * length(vec2(gr - g, gd - g)), 0.0, 1.0);
        }
        colour = overlay(kVolumeMode[i], colour, c, 1.0, uVolumeOpacity[i], uVolumeColourMap[i], edge, uVolumeParam[i],
                         centre, g);
    }
#endif
#ifdef PLANE_OVERLAY
    vec4 t = planeTexel(world);
    if (t.a > 0.0) {
        float g = planeGray(t);
        vec3 c = uPlaneColourMap >= 0 ? colourMap(uPlaneColourMap, g) : t.rgb;
        float edge = 0.0;
#if PLANE_MODE == MODE_EDGES
        edge = clamp(4.0 * length(vec2(planeGray(planeTexel(world + uStepRight)) - g,
                                       planeGray(planeTexel(world + uStepDown)) - g)), 0.0, 1.0);
#endif
        colour = overlay(PLANE_MODE, colour, c, t.a, uPlaneOpacity, max(uPlaneColourMap, 0), edge, uPlaneParam, centre, g);
    }
#endif
    for (int k = 0; k < uLineCount; ++k)
        if (segmentDistance(centre, uLines[k]) <= uLineHalfWidth) colour = uLineColours[k];
    imageStore(uOutput, uViewportOrigin + pixel, vec4(colour, 1.0));
}
