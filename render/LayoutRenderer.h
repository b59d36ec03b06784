// Renders a scene's workspace layout into one render target: each view of the layout into its
// rectangle, 3D views through RayCaster::march (with the world cursor's marker, when the layout
// has slice views that follow it) and slice/plane views through ReslicePass, over
// one GpuScene (every view reads the same resident textures). Used by `phasecast render`, the
// viewer, movies and the benchmark.
//
// Annotations hook: render() returns where each view went and, for slice views, the geometry
// it was drawn with (SliceGeometry::mmPerPixel gives a scale bar's length in pixels, the axes
// the orientation labels), so that view annotations are drawn from the same numbers.
#pragma once

#include "fusion/Image.h"
#include "fusion/SliceDrawing.h"
#include "render/FillPass.h"
#include "render/GpuScene.h"
#include "render/LinePass.h"
#include "render/RayCaster.h"
#include "render/ReslicePass.h"
#include "render/ViewRect.h"
#include "render/gl/Framebuffer.h"

#include <memory>
#include <optional>
#include <vector>

namespace phasecast::render {

struct PlacedView {
    fusion::ViewState view;
    ViewRect rect;
    std::optional<fusion::SliceGeometry> geometry;  // slice and plane views
};

// The view rectangles of a layout in a target of `size`.
std::vector<ViewRect> layoutViewRects(fusion::LayoutKind layout, ivec2 size);

class LayoutRenderer {
public:
    // The colour of the gaps between views: dark grey, so that black backgrounds stay apart.
    static constexpr FillPass::Rgba8 GapColour{48, 48, 52, 255};

    // The scene's workspace layout into the whole target; `seconds` is wall time (flicker).
    std::vector<PlacedView> render(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                                   const gl::Framebuffer& target, double seconds = 0.0);
    // The layout into the rectangle `area` of the target (the viewer's docked view area).
    std::vector<PlacedView> render(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                                   const gl::Framebuffer& target, ViewRect area, double seconds);
    // One view into one rectangle of a target.
    PlacedView renderView(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                          const fusion::ViewState& view, const gl::Framebuffer& target, ViewRect rect,
                          double seconds = 0.0);
    // Offscreen at `size`, read back (rows top-down): the layout, or one view alone.
    fusion::RgbaImage render(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                             ivec2 size, double seconds = 0.0);
    fusion::RgbaImage renderSingle(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                                   const fusion::ViewState& view, ivec2 size, double seconds = 0.0);

    RayCaster& rayCaster() { return caster_; }

private:
    const gl::Framebuffer& offscreen(ivec2 size);
    void markCursor(const fusion::Scene& scene, const fusion::SceneFrame& frame, const gl::Framebuffer& target, ViewRect rect);
    RayCaster caster_;
    ReslicePass reslice_;
    LinePass lines_;
    FillPass fill_;
    std::unique_ptr<gl::Framebuffer> offscreen_;
};

}  // namespace phasecast::render
