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

std::vector<render::PlacedView> AnnotatedView::draw(render::LayoutRenderer& renderer, const fusion::Scene& scene,
                                                    const fusion::SceneFrame& frame, const render::GpuScene& gpu,
                                                    const render::gl::Framebuffer& target, render::ViewRect rect,
                                                    double seconds) {
    std::vector<render::PlacedView> placed = renderer.render(scene, frame, gpu, target, rect, seconds);
    if (!annotations_) return placed;
    for (std::size_t i = 0; i < placed.size(); ++i) {
        const render::PlacedView& v = placed[i];
        ViewAnnotations a = v.geometry ? annotationsForSlice(scene, frame, v.geometry->right, v.geometry->up, v.geometry->mmPerPixel)
                                       : annotations3d(scene, frame, scene.camera);
        // The phase, frames, ED/ES and legend once a picture, in the first view.
        if (i > 0) asSecondaryView(a, viewTitle(scene, v.view.spec));
        if (v.geometry) a.content = sliceContentRect(scene, frame, v.view.spec, *v.geometry);
        // A plane view of a hidden plane shows nothing, no landmarks either.
        if (v.geometry || !v.view.spec.isSlice()) {
            a.landmarks = fusion::landmarkMarkers(scene, frame, scene.camera, v.geometry, v.rect.size);
            if (extraLandmark_)
                if (auto m = fusion::markerInView(scene, frame, scene.camera, v.geometry, v.rect.size, *extraLandmark_))
                    a.landmarks.push_back(*m);
            a.measurements = fusion::measurementOverlays(scene, frame, scene.camera, v.geometry, v.rect.size);
            if (extraMeasurement_)
                if (auto m = fusion::measurementOverlay(scene, frame, scene.camera, v.geometry, v.rect.size, *extraMeasurement_))
                    a.measurements.push_back(std::move(*m));
        }
        annotator_->draw(target, v.rect, a);
    }
    return placed;
}

fusion::RgbaImage AnnotatedView::render(render::LayoutRenderer& renderer, const fusion::Scene& scene,
                                        const fusion::SceneFrame& frame, const render::GpuScene& gpu, ivec2 size,
                                        double seconds) {
    const render::gl::Framebuffer& t = target(size);
    draw(renderer, scene, frame, gpu, t, {{0, 0}, size}, seconds);
    return t.read();
}

}  // namespace phasecast::annotations
