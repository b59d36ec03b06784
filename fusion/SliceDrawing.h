// Everything a slice or plane view draws, resolved on the CPU from the scene at one phase: the
// slice geometry, each visible volume with its window and colour map, the ultrasound plane of a
// `plane:N` view, and the lines on top (cursor crosshair, plane intersections). The GPU pass
// (render/ReslicePass) and the CPU reference (render/reference/CpuReslice) both draw exactly
// this, so that they differ only in arithmetic.
#pragma once

#include "fusion/Overlay.h"
#include "fusion/Views.h"

#include <memory>
#include <optional>
#include <vector>

namespace phasecast::fusion {

struct SliceVolume {
    std::size_t inFrame = 0;  // index into SceneFrame::volumes
    double windowLo = 0.0, windowHi = 1.0;  // physical values shown as black and as full colour
    LayerSliceStyle style;
    double modeParameter = 0.0;  // checker mm, swipe fraction, flicker 1 (shown) or 0
};

struct SlicePlane {
    std::size_t inFrame = 0;  // index into SceneFrame::planes
    LayerSliceStyle style;
    double modeParameter = 0.0;
};

struct ColouredSegment {
    PixelSegment segment;
    dvec3 colour{1.0};
};

struct SliceDrawing {
    SliceGeometry geometry;
    std::vector<SliceVolume> volumes;  // bottom first: the reference volume, then the others
    std::optional<SlicePlane> plane;   // plane:N views: the plane over the volumes
    std::vector<ColouredSegment> lines;
    double lineHalfWidth = 0.5;        // pixels; a pixel whose centre is this close is on the line
    dvec3 background{0.0};
};

inline constexpr std::size_t MaxSliceLines = 16;  // PC_MAX_VIEW_LINES in shaders/bindings.glsl

// The colour of plane layer i's intersection lines, and of the cursor crosshair.
dvec3 planeLineColour(std::size_t planeLayer);
inline constexpr dvec3 CrosshairColour{0.35, 1.0, 0.35};

// The automatic window of a volume sequence: its 1st and 99th percentile over the first frame,
// without its padding (fusion/VolumePadding.h) (computed once per sequence and kept while the
// sequence lives; over the first frame still on the host where frame 0's copy has gone;
// std::invalid_argument where none is).
dvec2 automaticWindow(const std::shared_ptr<const VolumeSequence>& sequence);

// What view `view` draws at this frame in a rectangle of `size` pixels; `seconds` is wall time
// (for flicker). Throws std::invalid_argument for a `3d` view or a missing plane.
SliceDrawing describeSlice(const Scene& scene, const SceneFrame& frame, const ViewState& view, ivec2 size,
                           double seconds = 0.0);

// The world cursor as a marker in a 3D view of `size` pixels: three segments along the LPS
// axes through it, `halfLengthMm` each way, projected through the camera's ray basis (the rays
// the march sends), in the view's top-down pixels. Segments behind the eye are left out.
std::vector<ColouredSegment> cursorMarker(const Camera& camera, ivec2 size, const WorldCursor& cursor, double halfLengthMm);

// Distance from a point to a segment, in pixels (the line test of the pass and the reference).
double distanceToSegment(dvec2 p, const PixelSegment& s);

}  // namespace phasecast::fusion
