#include "render/RayCaster.h"

#include "fusion/Clipping.h"
#include "fusion/PlaneTexels.h"
#include "fusion/VolumeTexels.h"
#include "render/Bindings.h"
#include "render/GlContext.h"
#include "render/gl/Framebuffer.h"

#include <epoxy/gl.h>

#include <cmath>
#include <cstring>
#include <tuple>

namespace phasecast::render {

using namespace fusion;

static_assert(TransferFunction::TableSize == PC_TF_SIZE, "transfer table size must match the shader");

namespace {
// The sampler uniform of array element i (bindless handles are set by name).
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

// The shader's Counters block (std430: five uints), in its order.
using MarchCounters = std::uint32_t[5];

RayCaster::RayCaster() = default;

MarchVariant RayCaster::marchVariant(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                                     TextureAccess access) const {
    MarchVariant v = variant(scene, frame, gpu, access);
    v.pairedSteps = pairedSteps_;
    v.tile = tile_;
    return v;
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

MarchVariant RayCaster::variant(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu, TextureAccess access) {
    MarchVariant v;
    v.volumes = int(frame.volumes.size());
    v.planes = int(frame.planes.size());
    v.clipPlanes = int(sceneClipping(scene, PC_MAX_CLIP_PLANES).planes.size());
    v.cropBox = scene.cropBox.enabled;
    v.layerClipPlanes = int(layerClipPlanes(scene, frame).size());
    v.layerCrop = anyLayerCrop(scene, frame);
    v.shadingMask = shadingMask(scene, frame);
    if (!frame.volumes.empty() && scene.render.mode == RenderMode::MaximumIntensity) v.projection = MarchProjection::Maximum;
    if (!frame.volumes.empty() && scene.render.mode == RenderMode::MinimumIntensity) v.projection = MarchProjection::Minimum;
    // Temporal blending per layer: only the layers that interpolate fetch their next frame.
    for (std::size_t i = 0; i < frame.volumes.size(); ++i)
        if (scene.volumes[frame.volumes[i].layer].interpolateTime) v.volumeBlend |= 1u << i;
    for (std::size_t i = 0; i < frame.planes.size(); ++i)
        if (scene.planes[frame.planes[i].layer].interpolateTime) v.planeBlend |= 1u << i;
    v.overlapMax = scene.render.overlap == OverlapMode::MaxOpacity;
    v.jitter = scene.render.jitter;
    // Samplers within what this driver offers a compute shader (GL 4.5 guarantees 16; NVIDIA
    // and llvmpipe offer 32): skipping goes first, then the scene cannot be drawn.
    const int volumes = v.volumes, planes = v.planes;
    const bool blend = (v.volumeBlend | v.planeBlend) != 0;
    const auto samplers = [&](bool skip) {
        return volumes * (1 + (blend ? 1 : 0) + (skip ? 1 : 0)) + (volumes > 0 ? 1 : 0) + planes * (blend ? 2 : 1);
    };
    if (access == TextureAccess::Bindless) {
        // Handles take no unit: every sampler the scene needs, and skipping always.
        v.bindless = true;
        v.skipEmpty = canSkip(scene, frame, gpu);
        return v;
    }
    const int limit = computeSamplerLimit();
    v.skipEmpty = canSkip(scene, frame, gpu) && samplers(true) <= limit;
    if (samplers(v.skipEmpty) > limit)
        throw ContextError("the scene needs " + std::to_string(samplers(v.skipEmpty)) + " texture samplers in one pass (" +
                           std::to_string(volumes) + " volumes, " + std::to_string(planes) + " planes" +
                           (blend ? ", temporal blending" : "") + "), more than this GPU's " + std::to_string(limit));
    return v;
}

const gl::Program& RayCaster::program(const MarchVariant& variant) {
    const std::string key = variant.key();
    auto it = programs_.find(key);
    if (it != programs_.end()) return it->second;
    gl::Program p = gl::Program::buildCompute("raycast.comp", variant.defines());
    // First use: the blocks the C++ side binds must be the ones the shader reads.
    p.requireBlock("MarchParams", PC_UNIFORM_MARCH, sizeof(MarchParams));
    if (variant.countSamples) p.requireBlock("Counters", PC_BUFFER_COUNTERS, sizeof(MarchCounters), GL_SHADER_STORAGE_BLOCK);
    return programs_.emplace(key, std::move(p)).first->second;
}

namespace {

void cameraParams(MarchParams& m, const Scene& scene, ViewRect rect) {
    const double aspect = double(rect.size.x) / double(rect.size.y);
    const RayBasis rays = scene.camera.rayBasis(aspect);
    m.uEye = glm::vec3(rays.eye);
    m.uForward = glm::vec3(rays.forward);
    m.uRightStep = glm::vec3(rays.rightStep);
    m.uUpStep = glm::vec3(rays.upStep);
    m.uViewport = glm::vec2(rect.size);
    m.uViewportOrigin = glm::ivec2(rect.origin.x, rect.origin.y);
    m.uStep = float(scene.stepMm());
    m.uTermination = float(scene.render.terminationOpacity);
    m.uBackground = glm::vec3(scene.render.background);
    m.uJitterSeed = scene.render.jitterSeed;
    m.uMaxSteps = 16384;
    m.uLightDirection = glm::vec3(-glm::normalize(rays.forward));
}

// The brick grid of volume i's layer, and the box around the occupied bricks of both frames.
void occupancyParams(march::MarchVolume& mv, const VolumeLayer& layer, const VolumeAtPhase& v, const GpuScene& gpu) {
    const ivec3 bricks = gpu.bricks(v.layer);
    const FrameView a = gpu.volumeFrame(layer, v.frames.a), b = gpu.volumeFrame(layer, v.frames.b);
    const glm::vec3 brickVoxels(gpu.brickVoxels(v.layer));
    mv.brickScale = glm::vec3(layer.sequence->geometry.dims) / brickVoxels;
    mv.brickOffset = 0.5f / brickVoxels;
    // Rays are clipped to the box around both frames' occupied bricks; a far-away point
    // where neither frame has one (the ray's span never reaches it).
    auto [lo, hi] = gpu.occupiedBox(v.layer, a.frame);
    const auto [loB, hiB] = gpu.occupiedBox(v.layer, b.frame);
    if (lo.x > hi.x) std::tie(lo, hi) = std::pair{loB, hiB};
    else if (loB.x <= hiB.x) std::tie(lo, hi) = std::pair{glm::min(lo, loB), glm::max(hi, hiB)};
    if (lo.x > hi.x) lo = hi = glm::vec3(-10.0f);
    mv.occupiedLo = lo;
    mv.occupiedHi = hi;
    mv.bricks = glm::ivec3(bricks.x, bricks.y, bricks.z);
    mv.occupancyZ = glm::ivec2(int(a.frame) * bricks.z, int(b.frame) * bricks.z);
}

void volumeParams(MarchParams& m, const Scene& scene, const SceneFrame& frame, const GpuScene& gpu) {
    const double step = scene.stepMm();
    for (std::size_t i = 0; i < frame.volumes.size(); ++i) {
        const VolumeAtPhase& v = frame.volumes[i];
        const VolumeLayer& layer = scene.volumes[v.layer];
        march::MarchVolume& mv = m.uVolumes[i];
        mv.textureFromWorld = glm::mat4(v.textureFromWorld);
        mv.tfFromTexel = glm::vec2(transferFromTexel(layer));
        mv.blend = float(v.frames.weight);
        mv.transferRow = (float(v.layer) + 0.5f) / float(PC_MAX_VOLUMES);
        if (gpu.occupancy(v.layer)) occupancyParams(mv, layer, v, gpu);
        mv.unitStepsPerStep = float(layer.transferFunction.unitDistanceMm / step);
        const Shading& s = layer.shading;
        if (!s.enabled) continue;  // read only where the layer's bit of SHADING_MASK is set
        mv.gradientDelta = glm::vec3(gradientDelta(layer));
        mv.gradientFromDifferences = glm::mat4(glm::mat3(gradientFromDifferences(layer, v.textureFromWorld)));
        mv.shading = glm::vec4(float(s.ambient), float(s.diffuse), float(s.specular), float(s.shininess));
    }
}

void planeParams(MarchParams& m, const Scene& scene, const SceneFrame& frame) {
    for (std::size_t i = 0; i < frame.planes.size(); ++i) {
        const PlaneAtPhase& pl = frame.planes[i];
        const PlaneLayer& layer = scene.planes[pl.layer];
        march::MarchPlane& mp = m.uPlanes[i];
        mp.planeFromWorld = glm::mat4(planeFromWorld(pl.worldFromTexture));
        mp.window = glm::vec2(planeWindowTransform(layer));
        mp.opacity = float(layer.opacity);
        mp.colourMap = layer.images->components >= 3 ? -1 : int(layer.colorMap);
        mp.blend = float(pl.frames.weight);
    }
}

void clipParams(MarchParams& m, const Scene& scene, const SceneFrame& frame) {
    const std::vector<glm::vec4> clips = floatPlanes(sceneClipping(scene, PC_MAX_CLIP_PLANES));
    for (std::size_t i = 0; i < clips.size(); ++i) m.uClipPlanes[i] = clips[i];
    if (scene.cropBox.enabled) {
        m.uCropLo = glm::vec3(scene.cropBox.lo);
        m.uCropHi = glm::vec3(scene.cropBox.hi);
    }
    const std::vector<LayerClip> layerClips = layerClipPlanes(scene, frame);
    for (std::size_t i = 0; i < layerClips.size(); ++i) {
        m.uLayerClips[i].plane = layerClips[i].plane;
        m.uLayerClips[i].owner = layerClips[i].owner;
    }
    const auto setCrop = [&](const CropBox& box, std::size_t index) {
        m.uLayerCrops[index].lo = box.enabled ? glm::vec3(box.lo) : glm::vec3(-1e30f);
        m.uLayerCrops[index].hi = box.enabled ? glm::vec3(box.hi) : glm::vec3(1e30f);
    };
    for (std::size_t i = 0; i < frame.volumes.size(); ++i) setCrop(scene.volumes[frame.volumes[i].layer].clipping.cropBox, i);
    for (std::size_t j = 0; j < frame.planes.size(); ++j)
        setCrop(scene.planes[frame.planes[j].layer].clipping.cropBox, PC_MAX_VOLUMES + j);
}

}  // namespace

MarchParams RayCaster::params(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu, ViewRect rect) {
    // Bounded here, not only by GpuScene: the arrays below are the block's fixed sizes.
    if (frame.volumes.size() > PC_MAX_VOLUMES || frame.planes.size() > PC_MAX_PLANES)
        throw ContextError("the march draws at most " + std::to_string(PC_MAX_VOLUMES) + " volumes and " +
                           std::to_string(PC_MAX_PLANES) + " planes");
    MarchParams m{};  // zeroed: padding and unused entries compare equal between uploads
    cameraParams(m, scene, rect);
    volumeParams(m, scene, frame, gpu);
    planeParams(m, scene, frame);
    clipParams(m, scene, frame);
    return m;
}

void RayCaster::bindTextures(const gl::Program& p, const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                             TextureAccess access) {
    for (std::size_t i = 0; i < frame.volumes.size(); ++i) {
        const VolumeAtPhase& v = frame.volumes[i];
        const VolumeLayer& layer = scene.volumes[v.layer];
        const FrameView a = gpu.volumeFrame(layer, v.frames.a), b = gpu.volumeFrame(layer, v.frames.b);
        useTexture(p, access, at("uVolumeA", i), GLuint(PC_UNIT_VOLUME_A + i), *a.texture);
        useTexture(p, access, at("uVolumeB", i), GLuint(PC_UNIT_VOLUME_B + i), *b.texture);
        if (const gl::Texture& occupancy = gpu.occupancy(v.layer))
            useTexture(p, access, at("uOccupancy", i), GLuint(PC_UNIT_OCCUPANCY + i), occupancy);
    }
    useTexture(p, access, "uTransfer", PC_UNIT_TRANSFER, gpu.transferFunctions());
    for (std::size_t i = 0; i < frame.planes.size(); ++i) {
        const PlaneAtPhase& pl = frame.planes[i];
        const PlaneLayer& layer = scene.planes[pl.layer];
        useTexture(p, access, at("uPlaneA", i), GLuint(PC_UNIT_PLANE_A + i), gpu.planeFrame(layer, pl.frames.a));
        useTexture(p, access, at("uPlaneB", i), GLuint(PC_UNIT_PLANE_B + i), gpu.planeFrame(layer, pl.frames.b));
    }
}

void RayCaster::prepare(const gl::Program& p, const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                        ViewRect rect, TextureAccess access) {
    const MarchParams m = params(scene, frame, gpu, rect);
    if (!paramBuffer_) paramBuffer_ = gl::Buffer::create(sizeof(MarchParams));
    if (!uploaded_ || std::memcmp(uploaded_.get(), &m, sizeof m) != 0) {
        paramBuffer_.write(&m, sizeof m);
        uploaded_ = std::make_unique<MarchParams>(m);
        ++paramUploads_;
    }
    paramBuffer_.bindUniform(PC_UNIFORM_MARCH);
    bindTextures(p, scene, frame, gpu, access);
}

void RayCaster::dispatch(const MarchVariant& variant, const Scene& scene, const SceneFrame& frame, const GpuScene& gpu,
                         const gl::Framebuffer& target, ViewRect rect, TextureAccess access) {
    const gl::Program& p = program(variant);
    prepare(p, scene, frame, gpu, rect, access);
    target.bindAsImage(PC_IMAGE_OUTPUT);
    p.dispatchCovering(rect.size);
}

void RayCaster::march(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu, const gl::Framebuffer& target,
                      ViewRect rect) {
    const TextureAccess access = textureAccess();
    dispatch(marchVariant(scene, frame, gpu, access), scene, frame, gpu, target, rect, access);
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
    MarchCounters counts{};
    if (!counters_) counters_ = gl::Buffer::create(sizeof counts);
    counters_.write(counts, sizeof counts);
    counters_.bindStorage(PC_BUFFER_COUNTERS);
    const TextureAccess access = textureAccess();
    MarchVariant variant = marchVariant(scene, frame, gpu, access);
    variant.countSamples = true;
    dispatch(variant, scene, frame, gpu, offscreen(size), {{0, 0}, size}, access);
    counters_.read(counts, sizeof counts);
    return {counts[0], counts[1], counts[2], counts[3], counts[4]};
}

}  // namespace phasecast::render
