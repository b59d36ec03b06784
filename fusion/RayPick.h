// Picking on the CPU: the ray through a pixel of the view, its first opaque hit in one volume
// layer (where the opacity accumulated along the ray by the renderer's optical model — trilinear
// samples, the layer's transfer function, opacity corrected for the ray step — first reaches a
// threshold) and its hit on one ultrasound plane. Used to place landmarks by clicking; no GL.
#pragma once

#include "fusion/Camera.h"
#include "fusion/SceneFrame.h"

#include <optional>

namespace phasecast::fusion {

struct PickRay {
    dvec3 origin;
    dvec3 direction;  // unit
};

// The ray through the centre of pixel (x, y) of a `viewport`-sized picture, rows top-down (as
// mouse coordinates and RgbaImage run); the same ray the ray caster sends through that pixel.
PickRay rayThroughPixel(const Camera& camera, ivec2 viewport, dvec2 pixel);

struct PickHit {
    dvec3 world;         // the hit point in the reference world, mm
    double distanceMm;   // along the ray from its origin
};

// The first point along the ray where the accumulated opacity of volume layer `layer` alone
// reaches `threshold`, with the scene's clip planes and crop box applied; nothing when the
// layer is hidden at this frame or the ray never gets that opaque. The point is resolved to
// within one ray step (scene.stepMm()).
std::optional<PickHit> pickVolume(const Scene& scene, const SceneFrame& frame, std::size_t layer, const PickRay& ray,
                                  double threshold = 0.5);

// Where the ray meets plane layer `layer` inside its frame (the rectangle; the sector mask
// is not consulted), with clip planes and crop box applied.
std::optional<PickHit> pickPlane(const Scene& scene, const SceneFrame& frame, std::size_t layer, const PickRay& ray);

}  // namespace phasecast::fusion
