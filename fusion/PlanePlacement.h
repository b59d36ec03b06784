// Where a 2D ultrasound plane lands when its file says nothing of where it lies in the patient
// (an echo DICOM has no Image Position; nor do videos): centred on the world cursor, in one of
// the standard transthoracic echo views laid out from the reference MR's acquired axes, so that
// a user starts from a picture in the heart and refines it (nudges, drags, landmarks,
// registration) instead of hunting for a 600 mm picture at the world origin.
//
// The views, for a short-axis cine MR whose slice axis runs along the left ventricle's long axis
// (ACDC and clinical cine stacks are planned so): the long axis is the MR's slice axis, its
// sign chosen towards the base (away from the apex, which points left, anterior and inferior);
// the other directions are the LPS axes projected onto the short-axis plane. Approximate by
// design: the MR carries no anatomy labels, so this is a starting pose, not a registration.
//   acquired  the MR's slice plane as acquired: image columns along the MR's columns, rows along its rows
//   psax      parasternal short axis: the slice plane, depth from anterior to posterior, the patient's left on the right
//   plax      parasternal long axis: the long axis and the anterior-posterior line, depth posterior, the base on the right
//   a4c       apical four-chamber: the long axis and the line from the right to the left ventricle (right-anterior to
//             left-posterior), depth from the apex to the base, the left ventricle on the right
//   a2c       apical two-chamber: the long axis and the short-axis line square to the four-chamber one, depth from the apex,
//             the anterior wall on the right
#pragma once

#include "fusion/SimulatedUltrasound.h"
#include "fusion/VolumeSequence.h"

#include <optional>
#include <string_view>

namespace phasecast::fusion {

enum class EchoView { Acquired, ParasternalShort, ParasternalLong, Apical4, Apical2 };

// "acquired", "psax", "plax", "a4c", "a2c".
const char* echoViewName(EchoView view);
std::optional<EchoView> parseEchoView(std::string_view name);
// Every view, in the order of the viewer's list.
inline constexpr EchoView kEchoViews[] = {EchoView::Acquired, EchoView::ParasternalShort, EchoView::ParasternalLong,
                                          EchoView::Apical4, EchoView::Apical2};

// The world directions of the image's columns (u, to the right), rows (v, down: the depth) and
// normal (u x v) for `view`, laid out from the reference grid (its slice axis: fusion::sliceAxis,
// else its third index axis). Orthonormal and right-handed.
dmat3 echoViewAxes(const VolumeGeometry& reference, EchoView view);

// The image point (in the image's own world, as its geometry places pixel centres) that the
// placement centres: the middle of the fan along its axis, halfway between its near and far
// radii (clipped to the image), where a fan is given; else the image's centre.
dvec3 placementCentre(const VolumeGeometry& image, const Sector* fan);

// worldFromImage (PlaneLayer::worldFromImage: applied after the image's own geometry) that puts
// placementCentre at `centre` with the image's axes along echoViewAxes. Rigid.
dmat4 placePlane(const VolumeGeometry& image, const Sector* fan, const VolumeGeometry& reference, const dvec3& centre,
                 EchoView view);

}  // namespace phasecast::fusion

namespace phasecast::fusion {

struct Scene;
struct PlaneLayer;

// Whether a grid is only its pixels' own frame: origin 0 and the identity axes, what the readers
// give a file that says nothing of where the image lies (an ultrasound DICOM has no Image
// Position; videos and pictures). A file that places an image exactly so is taken as unplaced.
bool unplacedGeometry(const VolumeGeometry& geometry);
// A plane the scene must place: no pose of its own (no worldFromImage, no tracking), no
// registration, and images whose geometry is unplacedGeometry.
bool needsPlacement(const PlaneLayer& plane);

// Gives plane `plane` of the scene the pose of placePlane in `view`: centred on the workspace
// cursor (unset: the reference volume's centre, fusion::centredCursor), laid out from the
// reference volume's axes (without a volume: the identity axes at the cursor), with the plane's
// fan where it has one. The plane's registration is left as it is: the pose is the one that puts
// the plane there as registered at phase 0.
void placePlaneAtCursor(Scene& scene, std::size_t plane, EchoView view);

}  // namespace phasecast::fusion
