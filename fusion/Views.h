// The review workspace's views as plain data: what a view shows (`3d`, `plane:N`, `axial`,
// `coronal`, `sagittal`, `oblique`, `acquired`), the world cursor that links the slice views,
// and the slice geometry that places every pixel of a slice view in the world. The GPU reslice
// pass, the CPU reference and picking all take their pixel -> world mapping from SliceGeometry,
// so that what is drawn, what is tested and what a click hits are one computation.
//
// Screen conventions (radiological, LPS world): axial is seen from the feet (screen right =
// patient left +x, screen up = anterior -y); coronal from the front (right = patient left +x,
// up = superior +z); sagittal from the patient's left (right = posterior +y, up = superior +z).
// The acquired view shows the reference volume's own grid: screen right = index +i, screen
// down = index +j, one slice of index k at a time.
#pragma once

#include "fusion/SceneFrame.h"
#include "fusion/ViewSpec.h"

#include <optional>
#include <vector>

namespace phasecast::fusion {

// Where a slice view's pixels are in the world. Pixel coordinates run as a picture's do:
// (0, 0) is the top-left corner of the top-left pixel, x right, y down; pixel centres are at
// integer + 0.5.
struct SliceGeometry {
    dvec3 centre{0.0};    // world point at the centre of the view
    dvec3 right{1.0, 0.0, 0.0};  // unit, screen right
    dvec3 up{0.0, 1.0, 0.0};     // unit, screen up
    double mmPerPixel = 1.0;
    ivec2 size{1, 1};     // pixels

    dvec3 normal() const { return glm::normalize(glm::cross(right, up)); }  // towards the viewer
    dvec3 worldAt(dvec2 pixel) const;
    // The pixel position of a world point projected onto the slice plane.
    dvec2 pixelAt(const dvec3& world) const;
    // Signed distance of a world point from the slice plane, mm.
    double distance(const dvec3& world) const { return glm::dot(world - centre, normal()); }
    // World at the top-left corner and the world step per pixel right / down: the GPU pass's
    // uniforms (world = corner + (x + 0.5) * stepRight + (y + 0.5) * stepDown).
    dvec3 topLeftCorner() const;
    dvec3 stepRight() const { return right * mmPerPixel; }
    dvec3 stepDown() const { return -up * mmPerPixel; }
};

// The cursor at the centre of the reference volume (or of the scene's bounds). Slice views fit
// the same box: the reference volume's (of a sparse volume, its signal's: fusion/VolumePadding.h),
// else the scene's.
WorldCursor centredCursor(const Scene& scene);
std::pair<dvec3, dvec3> sliceFitBounds(const Scene& scene, const SceneFrame& frame);

// The reference volume's voxel grid at this frame (registration applied): world from index.
// Nothing when the scene has no visible volume.
std::optional<dmat4> referenceWorldFromIndex(const Scene& scene, const SceneFrame& frame);

// The slice index of the `acquired` view for a cursor: the nearest slice of the reference grid,
// clamped to the grid.
int acquiredSlice(const Scene& scene, const SceneFrame& frame, const WorldCursor& cursor);

// The geometry of slice view `view` in a rectangle of `size` pixels, through the cursor; for
// `plane:N`, the plane's pose at this frame (the cursor does not move it). Throws
// std::invalid_argument for `3d`, a plane index out of range or a hidden plane.
SliceGeometry sliceGeometry(const Scene& scene, const SceneFrame& frame, const ViewState& view,
                            const WorldCursor& cursor, ivec2 size);

// A click at `pixel` of a slice view moves the cursor there (for `acquired`, it stays on the
// slice centre it is on).
WorldCursor clickCursor(const SliceGeometry& geometry, dvec2 pixel);

// Scrolling by `steps` moves the cursor along the view's normal by one voxel of the reference
// grid per step (the grid's spacing along that direction), or one acquired slice.
WorldCursor scrollCursor(const Scene& scene, const SceneFrame& frame, const ViewState& view,
                         const SliceGeometry& geometry, const WorldCursor& cursor, int steps);

// The thickness of one slice of a slice view with this normal: the reference grid's voxel
// spacing along it (for the acquired view, the slice spacing); 1 mm without a visible volume.
// Scrolling steps by it; a landmark within half of it of the plane is shown on the slice.
double sliceSpacingMm(const Scene& scene, const SceneFrame& frame, const dvec3& normal);

// A line segment in a view's pixel coordinates.
struct PixelSegment {
    dvec2 a{0.0}, b{0.0};
};

// Where ultrasound plane `plane` (its frame rectangle at this phase) crosses the slice plane,
// in the view's pixels; nothing when it does not cross (or lies in the plane).
std::optional<PixelSegment> planeIntersection(const SceneFrame& frame, std::size_t planeInFrame,
                                              const SliceGeometry& geometry);

}  // namespace phasecast::fusion
