// The 3D view as exported and shown: the ray caster's march into a view rectangle, then the
// view's annotations over it (unless turned off with --no-annotations). `render`, movie export,
// viewer screenshots and the viewer's window all draw through it, so that what is exported is
// what is shown.
#pragma once

#include "annotations/Annotator.h"

#include "fusion/Image.h"
#include "fusion/Scene.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"
#include "render/gl/Framebuffer.h"

#include <memory>

namespace phasecast::annotations {

class AnnotatedView {
public:
    // Needs the GL context current (the annotator is made at once, so that a missing GL
    // loader fails before any work).
    explicit AnnotatedView(bool annotations);

    bool annotations() const { return annotations_; }
    void setAnnotations(bool on);

    // Marches the scene into `rect` of `target` and annotates it.
    void draw(render::RayCaster& caster, const fusion::Scene& scene, const fusion::SceneFrame& frame,
              const render::GpuScene& gpu, const render::gl::Framebuffer& target, render::ViewRect rect);
    // Offscreen at `size`, read back (rows top-down): what `render` writes.
    fusion::RgbaImage render(render::RayCaster& caster, const fusion::Scene& scene, const fusion::SceneFrame& frame,
                             const render::GpuScene& gpu, ivec2 size);
    // A render target of this size, reused while the size stays.
    const render::gl::Framebuffer& target(ivec2 size);

private:
    bool annotations_;
    std::unique_ptr<Annotator> annotator_;
    std::unique_ptr<render::gl::Framebuffer> target_;
};

}  // namespace phasecast::annotations
