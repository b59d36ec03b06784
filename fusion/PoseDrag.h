// A mouse drag in a slice or plane view as a rigid motion of a moving modality (issue 11,
// interactive adjustment). Pure math on a view's SliceGeometry, no GL, no input:
//  - a translating drag moves the modality by the world offset between the pixels pressed and
//    released, which lies in the view's plane;
//  - a rotating drag turns it about the axis through the pivot (the world cursor) along the
//    view's normal, by the angle the mouse swept about the pivot's pixel;
// and the motion composed with the modality's registration, for every phase or for the key
// of the reference frame shown.
#pragma once

#include "fusion/Registration.h"
#include "fusion/Views.h"

#include <optional>
#include <vector>

namespace phasecast::fusion {

// The world translation (reference world, mm) that takes the point under `fromPixel` to the
// point under `toPixel`; it is parallel to the view's plane.
dmat4 dragTranslation(const SliceGeometry& view, dvec2 fromPixel, dvec2 toPixel);

// The signed angle (radians) the drag sweeps about the pivot's projection on the view,
// counter-clockwise as the viewer sees the screen positive (the right-hand rule about the
// view's normal, which points towards the viewer). 0 when either end is on the pivot.
double dragAngle(const SliceGeometry& view, const dvec3& pivot, dvec2 fromPixel, dvec2 toPixel);

// The rotation by `radians` about the line through `pivot` along `axis` (need not be unit).
dmat4 rotationAbout(const dvec3& pivot, const dvec3& axis, double radians);

// dragAngle's rotation about the view's normal through the pivot.
dmat4 dragRotation(const SliceGeometry& view, const dvec3& pivot, dvec2 fromPixel, dvec2 toPixel);

// The registration with a world motion applied after it: referenceFromModality' = motion *
// referenceFromModality. With no phase: every key (an identity registration becomes one key).
// With a phase: the registration becomes one key per reference frame phase (each keeping what
// the registration was there, sorted ascending) and only the key nearest `phase` moves.
Registration movedRegistration(const Registration& registration, const dmat4& motion, std::optional<double> phase,
                               const std::vector<double>& referenceFramePhases);

}  // namespace phasecast::fusion
