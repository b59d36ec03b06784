// The single ray-cast pass, a compute shader over screen tiles: binds the textures of the
// current phase (rebinding only, never uploading), writes the march's parameters (camera,
// per-modality matrices, clipping: render/MarchParams.h) into one uniform buffer when they
// change, and marches one ray per pixel into a view rectangle of a render target. Shader
// variants (render/MarchVariant.h) are built on first use, checked against the C++ side's
// block, and cached.
#pragma once

#include "fusion/Image.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/MarchParams.h"
#include "render/MarchVariant.h"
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

    // The variant a scene frame needs (with the caster's defaults: paired steps, the default
    // tile); with texture units, the scene's samplers are checked against the driver's limit
    // (ContextError beyond it). variantDefines: its #defines.
    static MarchVariant variant(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                                TextureAccess access = TextureAccess::Units);
    static std::vector<std::string> variantDefines(const fusion::Scene& scene, const fusion::SceneFrame& frame,
                                                   const GpuScene& gpu, TextureAccess access = TextureAccess::Units) {
        return variant(scene, frame, gpu, access).defines();
    }
    // What the march's uniform block holds for a view of `rect`.
    static MarchParams params(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                              ViewRect rect);
    // Uploads of the uniform block so far: one per change of the parameters, none for a
    // redraw of the same view.
    std::size_t paramUploads() const { return paramUploads_; }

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
    const gl::Program& program(const MarchVariant& variant);
    MarchVariant marchVariant(const fusion::Scene& scene, const fusion::SceneFrame& frame, const GpuScene& gpu,
                              TextureAccess access) const;
    // Writes the parameters into the uniform buffer if they changed, binds it and the textures.
    void prepare(const gl::Program& p, const fusion::Scene& scene, const fusion::SceneFrame& frame,
                 const GpuScene& gpu, ViewRect rect, TextureAccess access);
    static void bindTextures(const gl::Program& p, const fusion::Scene& scene, const fusion::SceneFrame& frame,
                             const GpuScene& gpu, TextureAccess access);
    void dispatch(const MarchVariant& variant, const fusion::Scene& scene, const fusion::SceneFrame& frame,
                  const GpuScene& gpu, const gl::Framebuffer& target, ViewRect rect, TextureAccess access);
    const gl::Framebuffer& offscreen(ivec2 size);
    std::map<std::string, gl::Program> programs_;
    std::unique_ptr<gl::Framebuffer> offscreen_;
    gl::Buffer counters_;
    gl::Buffer paramBuffer_;
    std::unique_ptr<MarchParams> uploaded_;  // what paramBuffer_ holds
    std::size_t paramUploads_ = 0;
    TextureAccessChoice access_;
    bool pairedSteps_ = true;
    ivec2 tile_{0, 0};  // 0: bindings.glsl's
};

}  // namespace phasecast::render
