#include "render/RayCaster.h"

#include "fusion/Clipping.h"
#include "fusion/PlaneTexels.h"
#include "fusion/VolumeTexels.h"
#include "render/Bindings.h"
#include "render/GlContext.h"
#include "render/gl/Framebuffer.h"

#include <epoxy/gl.h>

#include <cmath>
#include <tuple>

namespace phasecast::render {

using namespace fusion;

static_assert(TransferFunction::TableSize == PC_TF_SIZE, "transfer table size must match the shader");

namespace {
std::string at(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

std::vector<glm::vec4> floatPlanes(const ClipSet& set) {
    std::vector<glm::vec4> planes;
    for (const dvec4& p : set.planes) planes.emplace_back(p);
    return planes;
}

// Every layer's own clip planes of this frame, with the layer index the shader compares them to
// (volume i of the frame is i, plane j is PC_MAX_VOLUMES + j).
struct LayerClip { glm::vec4 plane; int owner; };
std::vector<LayerClip> layerClipPlanes(const Scene& scene, const SceneFrame& frame) {
    std::vector<LayerClip> out;
    const auto add = [&](const LayerClipping& c, int owner) {
        for (const dvec4& p : layerClipping(c, PC_MAX_CLIP_PLANES).planes) out.push_back({glm::vec4(p), owner});
    };
    for (std::size_t i = 0; i < frame.volumes.size(); ++i) add(scene.volumes[frame.volumes[i].layer].clipping, int(i));
    for (std::size_t j = 0; j < frame.planes.size(); ++j)
        add(scene.planes[frame.planes[j].layer].clipping, PC_MAX_VOLUMES + int(j));
    return out;
}

bool anyLayerCrop(const Scene& scene, const SceneFrame& frame) {
    for (const auto& v : frame.volumes)
        if (scene.volumes[v.layer].clipping.cropBox.enabled) return true;
    for (const auto& p : frame.planes)
        if (scene.planes[p.layer].clipping.cropBox.enabled) return true;
    return false;
}

// Bit i set when volume i of the frame is shaded.
unsigned shadingMask(const Scene& scene, const SceneFrame& frame) {
    unsigned mask = 0;
    for (std::size_t i = 0; i < frame.volumes.size(); ++i)
        if (scene.volumes[frame.volumes[i].layer].shading.enabled) mask |= 1u << i;
    return mask;
}
}  // namespace

RayCaster::RayCaster() = default;

std::vector<std::string> RayCaster::marchDefines(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                                 TextureAccess access) const {
    std::vector<std::string> d = variantDefines(scene, frame, gpu, access);
    if (pairedSteps_) d.push_back("PAIRED_STEPS");
    if (tile_.x > 0 && tile_.y > 0) {
        d.push_back("PC_TILE_X " + std::to_string(tile_.x));
        d.push_back("PC_TILE_Y " + std::to_string(tile_.y));
    }
    return d;
}

void RayCaster::setTextureAccess(TextureAccess access) { access_.set(access); }
TextureAccess RayCaster::textureAccess() { return access_.get(); }

// GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS of the current context.
static int computeSamplerLimit() {
    GLint units = 0;
    glGetIntegerv(GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS, &units);
    return int(units);
}

// Empty-space skipping needs an occupancy texture for every volume the frame marches.
static bool canSkip(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu) {
    if (!scene.render.skipEmptySpace || frame.volumes.empty()) return false;
    // A projection takes the extreme value along the whole ray, which may lie in a brick that
    // classifies as transparent: only compositing may leap over empty space.
    if (scene.render.mode != RenderMode::Composite) return false;
    for (const auto& v : frame.volumes)
        if (!gpu.occupancy(v.layer)) return false;
    return true;
}

std::vector<std::string> RayCaster::variantDefines(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                                   TextureAccess access) {
    std::vector<std::string> d;
    d.push_back("NUM_VOLUMES " + std::to_string(frame.volumes.size()));
    d.push_back("NUM_PLANES " + std::to_string(frame.planes.size()));
    d.push_back("NUM_CLIP_PLANES " + std::to_string(sceneClipping(scene, PC_MAX_CLIP_PLANES).planes.size()));
    if (scene.cropBox.enabled) d.push_back("CROP_BOX");
    d.push_back("LAYER_CLIP_PLANES " + std::to_string(layerClipPlanes(scene, frame).size()));
    if (anyLayerCrop(scene, frame)) d.push_back("LAYER_CROP");
    if (const unsigned mask = shadingMask(scene, frame)) d.push_back("SHADING_MASK " + std::to_string(mask));
    if (!frame.volumes.empty() && scene.render.mode == RenderMode::MaximumIntensity) d.push_back("PROJECTION_MAX");
    if (!frame.volumes.empty() && scene.render.mode == RenderMode::MinimumIntensity) d.push_back("PROJECTION_MIN");
    // Temporal blending per layer: only the layers that interpolate fetch their next frame.
    unsigned volumeBlend = 0, planeBlend = 0;
    for (std::size_t i = 0; i < frame.volumes.size(); ++i)
        if (scene.volumes[frame.volumes[i].layer].interpolateTime) volumeBlend |= 1u << i;
    for (std::size_t i = 0; i < frame.planes.size(); ++i)
        if (scene.planes[frame.planes[i].layer].interpolateTime) planeBlend |= 1u << i;
    if (volumeBlend | planeBlend) {
        d.push_back("TEMPORAL_BLEND");
        d.push_back("VOLUME_BLEND_MASK " + std::to_string(volumeBlend) + "u");
        d.push_back("PLANE_BLEND_MASK " + std::to_string(planeBlend) + "u");
    }
    if (scene.render.overlap == OverlapMode::MaxOpacity) d.push_back("OVERLAP_MAX");
    if (scene.render.jitter) d.push_back("JITTER");
    // Samplers within what this driver offers a compute shader (GL 4.5 guarantees 16; NVIDIA
    // and llvmpipe offer 32): skipping goes first, then the scene cannot be drawn.
    const int volumes = int(frame.volumes.size()), planes = int(frame.planes.size());
    const bool blend = (volumeBlend | planeBlend) != 0;
    const auto samplers = [&](bool skip) {
        return volumes * (1 + (blend ? 1 : 0) + (skip ? 1 : 0)) + (volumes > 0 ? 1 : 0) + planes * (blend ? 2 : 1);
    };
    if (access == TextureAccess::Bindless) {
        // Handles take no unit: every sampler the scene needs, and skipping always.
        d.push_back("BINDLESS");
        if (canSkip(scene, frame, gpu)) d.push_back("SKIP_EMPTY");
        return d;
    }
    const int limit = computeSamplerLimit();
    const bool skip = canSkip(scene, frame, gpu) && samplers(true) <= limit;
    if (samplers(skip) > limit)
        throw ContextError("the scene needs " + std::to_string(samplers(skip)) + " texture samplers in one pass (" +
                           std::to_string(volumes) + " volumes, " + std::to_string(planes) + " planes" +
                           (blend ? ", temporal blending" : "") + "), more than this GPU's " + std::to_string(limit));
    if (skip) d.push_back("SKIP_EMPTY");
    return d;
}

const gl::Program& RayCaster::program(const std::vector<std::string>& defines) {
    std::string key;
    for (const auto& d : defines) key += d + ";";
    auto it = programs_.find(key);
    if (it == programs_.end()) it = programs_.emplace(key, gl::Program::buildCompute("raycast.comp", defines)).first;
    return it->second;
}

void RayCaster::setUniforms(const gl::Program& p, const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                            ViewRect rect, TextureAccess access) const {
    const double aspect = double(rect.size.x) / double(rect.size.y);
    const RayBasis rays = scene.camera.rayBasis(aspect);
    const double step = scene.stepMm();
    p.set("uEye", glm::vec3(rays.eye));
    p.set("uForward", glm::vec3(rays.forward));
    p.set("uRightStep", glm::vec3(rays.rightStep));
    p.set("uUpStep", glm::vec3(rays.upStep));
    p.set("uViewport", glm::vec2(rect.size));
    p.set("uStep", float(step));
    p.set("uTermination", float(scene.render.terminationOpacity));
    p.set("uBackground", glm::vec3(scene.render.background));
    glProgramUniform1ui(p.id(), p.location("uJitterSeed"), scene.render.jitterSeed);
    p.set("uMaxSteps", 16384);

    for (std::size_t i = 0; i < frame.volumes.size(); ++i) {
        const VolumeAtPhase& v = frame.volumes[i];
        const VolumeLayer& layer = scene.volumes[v.layer];
        const FrameView a = gpu.volumeFrame(layer, v.frames.a), b = gpu.volumeFrame(layer, v.frames.b);
        useTexture(p, access, at("uVolumeA", i), GLuint(PC_UNIT_VOLUME_A + i), *a.texture);
        useTexture(p, access, at("uVolumeB", i), GLuint(PC_UNIT_VOLUME_B + i), *b.texture);
        p.set(at("uTextureFromWorld", i), glm::mat4(v.textureFromWorld));
        p.set(at("uTfFromTexel", i), glm::vec2(transferFromTexel(layer)));
        p.set(at("uVolumeBlend", i), float(v.frames.weight));
        p.set(at("uTransferRow", i), (float(v.layer) + 0.5f) / float(PC_MAX_VOLUMES));
        if (const gl::Texture& occupancy = gpu.occupancy(v.layer)) {
            const ivec3 bricks = gpu.bricks(v.layer);
            useTexture(p, access, at("uOccupancy", i), GLuint(PC_UNIT_OCCUPANCY + i), occupancy);
            const glm::vec3 brickVoxels(gpu.brickVoxels(v.layer));
            p.set(at("uBrickScale", i), glm::vec3(layer.sequence->geometry.dims) / brickVoxels);
            p.set(at("uBrickOffset", i), 0.5f / brickVoxels);
            // Rays are clipped to the box around both frames' occupied bricks; a far-away point
            // where neither frame has one (the ray's span never reaches it).
            auto [lo, hi] = gpu.occupiedBox(v.layer, a.frame);
            const auto [loB, hiB] = gpu.occupiedBox(v.layer, b.frame);
            if (lo.x > hi.x) std::tie(lo, hi) = std::pair{loB, hiB};
            else if (loB.x <= hiB.x) std::tie(lo, hi) = std::pair{glm::min(lo, loB), glm::max(hi, hiB)};
            if (lo.x > hi.x) lo = hi = glm::vec3(-10.0f);
            p.set(at("uOccupiedLo", i), lo);
            p.set(at("uOccupiedHi", i), hi);
            glProgramUniform3i(p.id(), p.location(at("uBricks", i)), bricks.x, bricks.y, bricks.z);
            glProgramUniform2i(p.id(), p.location(at("uOccupancyZ", i)), int(a.frame) * bricks.z, int(b.frame) * bricks.z);
        }
        p.set(at("uUnitStepsPerStep", i), float(layer.transferFunction.unitDistanceMm / step));
    }
    useTexture(p, access, "uTransfer", PC_UNIT_TRANSFER, gpu.transferFunctions());
    for (std::size_t i = 0; i < frame.planes.size(); ++i) {
        const PlaneAtPhase& pl = frame.planes[i];
        const PlaneLayer& layer = scene.planes[pl.layer];
        useTexture(p, access, at("uPlaneA", i), GLuint(PC_UNIT_PLANE_A + i), gpu.planeFrame(layer, pl.frames.a));
        useTexture(p, access, at("uPlaneB", i), GLuint(PC_UNIT_PLANE_B + i), gpu.planeFrame(layer, pl.frames.b));
        p.set(at("uPlaneFromWorld", i), glm::mat4(planeFromWorld(pl.worldFromTexture)));
        p.set(at("uPlaneWindow", i), glm::vec2(planeWindowTransform(layer)));
        p.set(at("uPlaneOpacity", i), float(layer.opacity));
        p.set(at("uPlaneColourMap", i), layer.images->components >= 3 ? -1 : int(layer.colorMap));
        p.set(at("uPlaneBlend", i), float(pl.frames.weight));
    }
    setClipUniforms(p, scene, frame);
    setShadingUniforms(p, scene, frame, rays.forward);

    glProgramUniform2i(p.id(), p.location("uViewportOrigin"), rect.origin.x, rect.origin.y);
}

void RayCaster::setClipUniforms(const gl::Program& p, const Scene& scene, const SceneFrame& frame) {
    const std::vector<glm::vec4> clips = floatPlanes(sceneClipping(scene, PC_MAX_CLIP_PLANES));
    for (std::size_t i = 0; i < clips.size(); ++i) p.set(at("uClipPlanes", i), clips[i]);
    if (scene.cropBox.enabled) {
        p.set("uCropLo", glm::vec3(scene.cropBox.lo));
        p.set("uCropHi", glm::vec3(scene.cropBox.hi));
    }
    const std::vector<LayerClip> layerClips = layerClipPlanes(scene, frame);
    for (std::size_t i = 0; i < layerClips.size(); ++i) {
        p.set(at("uLayerClipPlanes", i), layerClips[i].plane);
        p.set(at("uLayerClipOwner", i), layerClips[i].owner);
    }
    if (!anyLayerCrop(scene, frame)) return;
    const auto setCrop = [&](const CropBox& box, std::size_t index) {
        p.set(at("uLayerCropLo", index), box.enabled ? glm::vec3(box.lo) : glm::vec3(-1e30f));
        p.set(at("uLayerCropHi", index), box.enabled ? glm::vec3(box.hi) : glm::vec3(1e30f));
    };
    for (std::size_t i = 0; i < frame.volumes.size(); ++i) setCrop(scene.volumes[frame.volumes[i].layer].clipping.cropBox, i);
    for (std::size_t j = 0; j < frame.planes.size(); ++j)
        setCrop(scene.planes[frame.planes[j].layer].clipping.cropBox, PC_MAX_VOLUMES + j);
}

void RayCaster::setShadingUniforms(const gl::Program& p, const Scene& scene, const SceneFrame& frame, const dvec3& forward) {
    if (!shadingMask(scene, frame)) return;
    p.set("uLightDirection", glm::vec3(-glm::normalize(forward)));
    for (std::size_t i = 0; i < frame.volumes.size(); ++i) {
        const VolumeLayer& layer = scene.volumes[frame.volumes[i].layer];
        const Shading& s = layer.shading;
        p.set(at("uGradientDelta", i), glm::vec3(gradientDelta(layer)));
        p.set(at("uGradientFromDifferences", i), glm::mat3(gradientFromDifferences(layer, frame.volumes[i].textureFromWorld)));
        p.set(at("uShading", i), glm::vec4(float(s.ambient), float(s.diffuse), float(s.specular), float(s.shininess)));
    }
}

void RayCaster::march(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu, const gl::Framebuffer& target,
                      ViewRect rect) {
    const TextureAccess access = textureAccess();
    const gl::Program& p = program(marchDefines(scene, frame, gpu, access));
    setUniforms(p, scene, frame, gpu, rect, access);
    target.bindAsImage(PC_IMAGE_OUTPUT);
    p.dispatchCovering(rect.size);
}

const gl::Framebuffer& RayCaster::offscreen(ivec2 size) {
    // One offscreen target, reused while the size stays (movie frames, phase after phase).
    if (!offscreen_ || offscreen_->width() != size.x || offscreen_->height() != size.y)
        offscreen_ = std::make_unique<gl::Framebuffer>(size.x, size.y);
    return *offscreen_;
}

RgbaImage RayCaster::render(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu, ivec2 size) {
    const gl::Framebuffer& target = offscreen(size);
    march(scene, frame, gpu, target, {{0, 0}, size});
    return target.read();
}

std::uint64_t RayCaster::countSamples(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu, ivec2 size) {
    return countMarch(scene, frame, gpu, size).samples;
}

RayCaster::MarchCounts RayCaster::countMarch(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                             ivec2 size) {
    std::uint32_t counts[5] = {0, 0, 0, 0, 0};  // the shader's Counters block (std430: five uints)
    if (!counters_) counters_ = gl::Buffer::create(sizeof counts);
    counters_.write(counts, sizeof counts);
    counters_.bindStorage(PC_BUFFER_COUNTERS);
    const TextureAccess access = textureAccess();
    std::vector<std::string> defines = marchDefines(scene, frame, gpu, access);
    defines.push_back("COUNT_SAMPLES");
    const gl::Program& p = program(defines);
    const gl::Framebuffer& target = offscreen(size);
    setUniforms(p, scene, frame, gpu, {{0, 0}, size}, access);
    target.bindAsImage(PC_IMAGE_OUTPUT);
    p.dispatchCovering(size);
    counters_.read(counts, sizeof counts);
    return {counts[0], counts[1], counts[2], counts[3], counts[4]};
}

}  // namespace phasecast::render
