// A perspective camera in the LPS world (mm): eye, target and up, with orbit, zoom and pan,
// and the standard anatomical views. Default field of view 60 degrees as in Zhang et al.
#pragma once

#include "fusion/Math.h"

#include <string>

namespace phasecast::fusion {

enum class AnatomicalView { Anterior, Posterior, Left, Right, Superior, Inferior };
const char* anatomicalViewName(AnatomicalView view);

// What a ray caster needs to send one ray through each pixel: the ray through normalized
// device coordinates (x, y) has direction normalize(forward + x * rightStep + y * upStep).
struct RayBasis {
    dvec3 eye, forward, rightStep, upStep;
};

struct Camera {
    dvec3 eye{0.0, -500.0, 0.0};
    dvec3 target{0.0, 0.0, 0.0};
    dvec3 up{0.0, 0.0, 1.0};
    double fovYDegrees = 60.0;
    bool operator==(const Camera&) const = default;

    dmat4 viewFromWorld() const;
    dmat4 clipFromView(double aspect) const;  // near/far chosen from the distance to target
    // The inverse of clip * view: takes normalized device coordinates back to the world.
    dmat4 worldFromClip(double aspect) const;

    RayBasis rayBasis(double aspect) const;

    double distance() const { return glm::length(eye - target); }
    // Rotates the eye about the target: azimuth about `up`, elevation about the right axis.
    void orbit(double azimuthDegrees, double elevationDegrees);
    void zoom(double factor);         // distance divided by factor
    void pan(double dxFraction, double dyFraction);  // fractions of the view height

    // Looks at the bounds from a side of the patient, fitting them into the view.
    static Camera standardView(AnatomicalView view, const dvec3& boundsLo, const dvec3& boundsHi,
                               double fovYDegrees = 60.0);
};

}  // namespace phasecast::fusion
