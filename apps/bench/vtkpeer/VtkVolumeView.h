// VTK 9.1's vtkGPUVolumeRayCastMapper set up like phasecast's march of a scene's reference
// volume: the same frames (vtkImageData over the sequence's buffers, no copy), voxel geometry,
// camera (position, focal point, view-up, vertical view angle), step (no automatic sample
// distance), transfer function (colour and opacity control points, opacity unit distance),
// black background and picture size. It renders through a vtkGenericOpenGLRenderWindow into
// the OpenGL context the caller owns and has made current (an EGL one, render::GlContext);
// VTK draws into its own framebuffer objects there. No VTK type appears in this header, so that
// timing code can use libepoxy next to it.
#pragma once

#include "fusion/Image.h"
#include "fusion/Scene.h"

#include <functional>
#include <memory>
#include <string>

namespace phasecast::bench {

class VtkVolumeView {
public:
    // `makeCurrent` makes the caller's context current again when VTK asks for it. Throws
    // render::ContextError when VTK cannot use the context.
    VtkVolumeView(const fusion::Scene& scene, ivec2 size, std::function<void()> makeCurrent);
    ~VtkVolumeView();
    VtkVolumeView(const VtkVolumeView&) = delete;
    VtkVolumeView& operator=(const VtkVolumeView&) = delete;

    // "VTK 9.1.0 vtkGPUVolumeRayCastMapper": what drew the peer's pictures.
    static std::string version();
    std::size_t frameCount() const;
    // Sets the mapper's input to frame k's image data, as Slicer's sequence browser does on a
    // phase change (VTK re-uploads the volume at the next render).
    void showFrame(std::size_t k);
    // One vtkRenderWindow::Render(): VTK's picture, its GL state saved and restored around it.
    void render();
    // The picture of the last render, rows top-down.
    fusion::RgbaImage read();

private:
    struct Pipeline;
    std::unique_ptr<Pipeline> p_;
};

}  // namespace phasecast::bench
