// The live benchmark's display: draws a live frame texture (render/LiveTextureRing.h) into an
// offscreen picture and waits on a fence after the draw, which marks the frame "presented": the
// moment a swap could show it. Headless, so no swap interval: a window would add up to one
// refresh period of waiting for vsync (docs/PERFORMANCE.md).
#pragma once

#include "fusion/Math.h"
#include "fusion/Image.h"
#include "render/gl/Framebuffer.h"
#include "render/gl/Program.h"
#include "render/gl/Texture.h"

namespace phasecast::render {

class LivePresenter {
public:
    // A picture of `size` pixels; `volume`: frames are 3D textures (their middle slice is drawn).
    LivePresenter(ivec2 size, bool volume);
    // Draws `frame` into the picture and returns once the GPU has finished the draw.
    void present(const gl::Texture& frame);
    fusion::RgbaImage picture() const { return target_.read(); }

private:
    gl::Framebuffer target_;
    gl::Program program_;
};

}  // namespace phasecast::render
