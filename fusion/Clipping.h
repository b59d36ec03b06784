// The one clip test of the optical model, in world coordinates: half-spaces (keep
// dot(n, x) + d >= 0) and an axis-aligned crop box. The scene's set applies to every layer; each
// layer may add its own (LayerClipping). The CPU reference, picking and the GPU uniforms are made
// from these sets; shaders/raycast/clip.glsl mirrors the two tests.
#pragma once

#include "fusion/Scene.h"

#include <vector>

namespace phasecast::fusion {

struct ClipSet {
    std::vector<dvec4> planes;  // (unit normal, d): keeps dot(normal, x) + d >= 0
    bool crop = false;
    dvec3 lo{0.0}, hi{0.0};

    bool empty() const { return planes.empty() && !crop; }
    // Narrows [t0, t1] to the part of the ray o + t d that survives (convex: one interval).
    void clipInterval(const dvec3& o, const dvec3& d, double& t0, double& t1) const;
    bool survives(const dvec3& x) const;
};

// The enabled planes (at most maxPlanes, in order) and the crop box if enabled.
ClipSet clipSet(const std::vector<ClipPlane>& planes, const CropBox& box, std::size_t maxPlanes);
inline ClipSet sceneClipping(const Scene& scene, std::size_t maxPlanes) {
    return clipSet(scene.clipPlanes, scene.cropBox, maxPlanes);
}
inline ClipSet layerClipping(const LayerClipping& c, std::size_t maxPlanes) { return clipSet(c.planes, c.cropBox, maxPlanes); }

// A clip plane along ultrasound plane `planeLayer` (its pose at `phase`) that keeps the side away
// from `eye`: given to the MR alone, it cuts the MR open along the plane, which then shows whole
// in front of the cut surface. The plane need not be visible.
ClipPlane clipAlongPlane(const Scene& scene, std::size_t planeLayer, double phase, const dvec3& eye);

}  // namespace phasecast::fusion
