// Burns a view's annotations into its rectangle of a render target: an ImGui context of its
// own (so it never disturbs the viewer's), the embedded font's atlas, and the ImGui OpenGL3
// backend drawing the frame's draw list into the target's framebuffer. Works on the headless
// EGL context as in a window; needs the GL context current when made, used and destroyed.
#pragma once

#include "annotations/AnnotationFont.h"
#include "annotations/AnnotationLayout.h"
#include "annotations/Annotations.h"
#include "render/ViewRect.h"
#include "render/gl/Framebuffer.h"

struct ImGuiContext;
struct ImDrawList;

namespace phasecast::annotations {

class Annotator {
public:
    // Throws render::ContextError when the ImGui backend cannot reach OpenGL.
    Annotator();
    ~Annotator();
    Annotator(const Annotator&) = delete;
    Annotator& operator=(const Annotator&) = delete;

    // Draws the annotations of `a` into `rect` of `target` (after the view's pass wrote it).
    void draw(const render::gl::Framebuffer& target, render::ViewRect rect, const ViewAnnotations& a);
    // Draws into the framebuffer bound for drawing (0: the window) of this size.
    void drawInto(unsigned framebuffer, ivec2 targetSize, render::ViewRect rect, const ViewAnnotations& a);
    AnnotationLayout layout(ivec2 targetSize, render::ViewRect rect, const ViewAnnotations& a) const {
        return layoutAnnotations(fonts_, targetSize, rect, a);
    }

private:
    void build(ImDrawList& dl, const AnnotationLayout& l, const ViewAnnotations& a) const;
    AnnotationFonts fonts_;
    ImGuiContext* context_ = nullptr;
};

}  // namespace phasecast::annotations
