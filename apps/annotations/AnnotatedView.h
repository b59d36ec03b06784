// The views as exported and shown: the scene's workspace layout drawn by the layout renderer
// (3D views marched, slice and plane views resliced) into a rectangle of a render target, then
// each view's annotations over it (orientation, phase/time, ED/ES, legend; a scale bar in slice
// views; the scene's landmarks as numbered markers), unless turned off with --no-annotations. `render`, movie export, viewer screenshots
// and the viewer's window all draw through it, so that what is exported is what is shown.
#pragma once

#include "annotations/Annotator.h"

#include "fusion/Image.h"
#include "fusion/LandmarkMarkers.h"
#include "fusion/Scene.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/LayoutRenderer.h"
#include "render/gl/Framebuffer.h"

#include <memory>
#include <optional>
#include <vector>

namespace phasecast::annotations {

class AnnotatedView {
public:
    // Needs the GL context current (the annotator is made at once, so that a missing GL
    // loader fails before any work).
    explicit AnnotatedView(bool annotations);

    bool annotations() const { return annotations_; }
    void setAnnotations(bool on);

    // The layout into `rect` of `target`, annotated; `seconds` is wall time (flicker overlays).
    std::vector<render::PlacedView> draw(render::LayoutRenderer& renderer, const fusion::Scene& scene,
                                         const fusion::SceneFrame& frame, const render::GpuScene& gpu,
                                         const render::gl::Framebuffer& target, render::ViewRect rect,
                                         double seconds = 0.0);
    // Offscreen at `size`, read back (rows top-down): what `render` writes.
    fusion::RgbaImage render(render::LayoutRenderer& renderer, const fusion::Scene& scene, const fusion::SceneFrame& frame,
                             const render::GpuScene& gpu, ivec2 size, double seconds = 0.0);
    // A point drawn as a landmark marker beside the scene's landmarks (the viewer's reference
    // point of a pair being placed), until set to nothing.
    void setExtraLandmark(std::optional<fusion::LandmarkMarker> marker) { extraLandmark_ = std::move(marker); }
    // A measurement drawn beside the scene's (the viewer's one being placed, following the
    // mouse with its value), until set to nothing.
    void setExtraMeasurement(std::optional<fusion::Measurement> m) { extraMeasurement_ = std::move(m); }
    // A render target of this size, reused while the size stays.
    const render::gl::Framebuffer& target(ivec2 size);

private:
    bool annotations_;
    std::unique_ptr<Annotator> annotator_;
    std::unique_ptr<render::gl::Framebuffer> target_;
    std::optional<fusion::LandmarkMarker> extraLandmark_;
    std::optional<fusion::Measurement> extraMeasurement_;
};

}  // namespace phasecast::annotations
