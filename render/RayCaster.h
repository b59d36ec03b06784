// The single ray-cast pass, a compute shader over screen tiles: binds the textures of the
// current phase (rebinding only, never uploading), sets the per-modality matrices and marches
// one ray per pixel into a view rectangle of a render target. Shader variants are built on
// first use and cached.
#pragma once

#include "fusion/Image.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/TextureAccess.h"
#include "render/ViewRect.h"
#include "render/gl/Buffer.h"
#include "render/gl/Framebuffer.h"
#include "render/gl/Program.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace phasecast::render {

class RayCaster {
public:
    RayCaster();

    // Marches the scene at `frame` into `rect` of `target`.
    void march(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
               const gl::Framebuffer& target, ViewRect rect);
    // Renders offscreen at `size` and reads the picture back (rows top-down).
    fusion::RgbaImage render(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                             ivec2 size);
    // The volume samples the march takes for this picture (the COUNT_SAMPLES variant): work per
    // frame as a deterministic number, the same on llvmpipe and on a GPU.
    std::uint64_t countSamples(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                               ivec2 size);
    // The same count with its parts: samples with non-zero opacity (composited; skipping that
    // changes no pixel takes all of them), brick look-ups (empty-space skipping's overhead) and
    // volume fetches (each volume sampled at a step: with skipping only those whose brick there
    // is occupied) out of the volumes the steps were inside of. Projections (MIP/MinIP) count
    // no visible samples and no fetches.
    struct MarchCounts {
        std::uint64_t samples = 0, visibleSamples = 0, brickVisits = 0, volumeFetches = 0, volumesInside = 0;
    };
    MarchCounts countMarch(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu, ivec2 size);

    // The #defines of the variant a scene frame needs; with texture units, the scene's samplers
    // are checked against the driver's limit (ContextError beyond it).
    static std::vector<std::string> variantDefines(const fusion::Scene& scene, const fusion::SceneFrame& frame,
                                                   const GpuScene& gpu, TextureAccess access = TextureAccess::Units);

    // Units or bindless handles (render/TextureAccess.h): preferredTextureAccess() unless set.
    // Bindless needs GL_ARB_bindless_texture (ContextError without it).
    void setTextureAccess(TextureAccess access);
    TextureAccess textureAccess();

    // Two lattice samples fetched per loop iteration (PAIRED_STEPS, the default), so that each
    // ray's two chains of dependent fetches overlap; off: one a step. The same picture and
    // counts either way (PairedSteps tests); the bench's --single-step measures the other.
    void setPairedSteps(bool paired) { pairedSteps_ = paired; }
    // The march's work-group shape (default 8 x 8, PC_TILE_X/Y in bindings.glsl): measured by
    // bench --tiles.
    void setTile(ivec2 tile) { tile_ = tile; }

private:
    const gl::Program& program(const std::vector<std::string>& defines);
    std::vector<std::string> marchDefines(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                                          TextureAccess access) const;
    void setUniforms(const gl::Program& p, const fusion::Scene& scene, const fusion::SceneFrame& frame,
                     const GpuScene& gpu, ViewRect rect, TextureAccess access) const;
    static void setClipUniforms(const gl::Program& p, const fusion::Scene& scene, const fusion::SceneFrame& frame);
    static void setShadingUniforms(const gl::Program& p, const fusion::Scene& scene, const fusion::SceneFrame& frame,
                                   const dvec3& forward);
    const gl::Framebuffer& offscreen(ivec2 size);
    std::map<std::string, gl::Program> programs_;
    std::unique_ptr<gl::Framebuffer> offscreen_;
    gl::Buffer counters_;
    TextureAccessChoice access_;
    bool pairedSteps_ = true;
    ivec2 tile_{0, 0};  // 0: bindings.glsl's
};

}  // namespace phasecast::render
