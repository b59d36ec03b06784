// The single-pass ray caster: binds the textures of the current phase (rebinding only, never
// uploading), sets the per-modality matrices and draws one full-screen triangle into the
// bound framebuffer. Shader variants are built on first use and cached.
#pragma once

#include "fusion/Image.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/gl/Framebuffer.h"
#include "render/gl/Program.h"
#include "render/gl/VertexArray.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace phasecast::render {

class RayCaster {
public:
    RayCaster();

    // Draws the scene at `frame` into the currently bound framebuffer of `viewport` pixels.
    void draw(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu, ivec2 viewport);
    // Renders offscreen at `size` and reads the picture back (rows top-down).
    fusion::RgbaImage render(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                             ivec2 size);

    // The #defines of the variant a scene frame needs.
    static std::vector<std::string> variantDefines(const fusion::Scene& scene, const fusion::SceneFrame& frame);

private:
    const gl::Program& program(const std::vector<std::string>& defines);
    std::map<std::string, gl::Program> programs_;
    gl::VertexArray vao_;
    std::unique_ptr<gl::Framebuffer> offscreen_;
};

}  // namespace phasecast::render
