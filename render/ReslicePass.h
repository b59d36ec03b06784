// The slice and plane views' pass (shaders/reslice.comp), a compute shader over the same
// screen tiles and output-image convention as the ray march: it reslices every visible volume
// on a view's slice geometry from the resident textures of the current phase (binding, never
// uploading), puts a `plane:N` view's ultrasound frame over them and draws the crosshair and
// intersection lines, into a view rectangle of a render target. What it draws is a
// fusion::SliceDrawing; shader variants are built on first use and cached.
#pragma once

#include "fusion/SliceDrawing.h"
#include "render/GpuScene.h"
#include "render/TextureAccess.h"
#include "render/ViewRect.h"
#include "render/gl/Framebuffer.h"
#include "render/gl/Program.h"

#include <map>
#include <string>
#include <vector>

namespace phasecast::render {

class ReslicePass {
public:
    // Draws `drawing` (made for rect.size) into `rect` of `target`.
    void draw(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
              const fusion::SliceDrawing& drawing, const gl::Framebuffer& target, ViewRect rect);

    static std::vector<std::string> variantDefines(const fusion::Scene& scene, const fusion::SceneFrame& frame,
                                                   const fusion::SliceDrawing& drawing,
                                                   TextureAccess access = TextureAccess::Units);

    // As RayCaster's: units or bindless handles, preferredTextureAccess() unless set.
    void setTextureAccess(TextureAccess access);
    TextureAccess textureAccess();

private:
    const gl::Program& program(const std::vector<std::string>& defines);
    std::map<std::string, gl::Program> programs_;
    TextureAccessChoice access_;
};

}  // namespace phasecast::render
