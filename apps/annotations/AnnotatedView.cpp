#include "annotations/AnnotatedView.h"

#include "annotations/AnnotationContent.h"

namespace phasecast::annotations {

AnnotatedView::AnnotatedView(bool annotations) : annotations_(annotations) {
    if (annotations_) annotator_ = std::make_unique<Annotator>();
}

void AnnotatedView::setAnnotations(bool on) {
    annotations_ = on;
    if (on && !annotator_) annotator_ = std::make_unique<Annotator>();
}

const render::gl::Framebuffer& AnnotatedView::target(ivec2 size) {
    if (!target_ || target_->width() != size.x || target_->height() != size.y)
        target_ = std::make_unique<render::gl::Framebuffer>(size.x, size.y);
    return *target_;
}

void AnnotatedView::draw(render::RayCaster& caster, const fusion::Scene& scene, const fusion::SceneFrame& frame,
                         const render::GpuScene& gpu, const render::gl::Framebuffer& target, render::ViewRect rect) {
    caster.march(scene, frame, gpu, target, rect);
    if (annotations_) annotator_->draw(target, rect, annotations3d(scene, frame, scene.camera));
}

fusion::RgbaImage AnnotatedView::render(render::RayCaster& caster, const fusion::Scene& scene, const fusion::SceneFrame& frame,
                                        const render::GpuScene& gpu, ivec2 size) {
    const render::gl::Framebuffer& t = target(size);
    draw(caster, scene, frame, gpu, t, {{0, 0}, size});
    return t.read();
}

}  // namespace phasecast::annotations
