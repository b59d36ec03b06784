#include "render/RayCaster.h"

#include "fusion/PlaneTexels.h"
#include "fusion/VolumeTexels.h"
#include "render/Bindings.h"
#include "render/gl/Framebuffer.h"

#include <cmath>

namespace phasecast::render {

using namespace fusion;

static_assert(TransferFunction::TableSize == PC_TF_SIZE, "transfer table size must match the shader");

namespace {
std::string at(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

std::vector<glm::vec4> activeClipPlanes(const Scene& scene) {
    std::vector<glm::vec4> planes;
    for (const auto& c : scene.clipPlanes) {
        if (!c.enabled) continue;
        const dvec3 n = glm::normalize(c.normal);
        planes.emplace_back(glm::vec3(n), float(-glm::dot(n, c.point)));
    }
    if (planes.size() > PC_MAX_CLIP_PLANES) planes.resize(PC_MAX_CLIP_PLANES);
    return planes;
}
}  // namespace

RayCaster::RayCaster() : vao_(gl::VertexArray::create()) {}

std::vector<std::string> RayCaster::variantDefines(const Scene& scene, const SceneFrame& frame) {
    std::vector<std::string> d;
    d.push_back("NUM_VOLUMES " + std::to_string(frame.volumes.size()));
    d.push_back("NUM_PLANES " + std::to_string(frame.planes.size()));
    d.push_back("NUM_CLIP_PLANES " + std::to_string(activeClipPlanes(scene).size()));
    if (scene.cropBox.enabled) d.push_back("CROP_BOX");
    bool blend = false;
    for (const auto& v : frame.volumes) blend |= scene.volumes[v.layer].interpolateTime;
    for (const auto& p : frame.planes) blend |= scene.planes[p.layer].interpolateTime;
    if (blend) d.push_back("TEMPORAL_BLEND");
    if (scene.render.overlap == OverlapMode::MaxOpacity) d.push_back("OVERLAP_MAX");
    if (scene.render.jitter) d.push_back("JITTER");
    return d;
}

const gl::Program& RayCaster::program(const std::vector<std::string>& defines) {
    std::string key;
    for (const auto& d : defines) key += d + ";";
    auto it = programs_.find(key);
    if (it == programs_.end()) it = programs_.emplace(key, gl::Program::build("fullscreen.vert", "raycast.frag", defines)).first;
    return it->second;
}

void RayCaster::draw(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu, ivec2 viewport) {
    const gl::Program& p = program(variantDefines(scene, frame));
    const double aspect = double(viewport.x) / double(viewport.y);
    const RayBasis rays = scene.camera.rayBasis(aspect);
    const double step = scene.stepMm();
    p.set("uEye", glm::vec3(rays.eye));
    p.set("uForward", glm::vec3(rays.forward));
    p.set("uRightStep", glm::vec3(rays.rightStep));
    p.set("uUpStep", glm::vec3(rays.upStep));
    p.set("uViewport", glm::vec2(viewport));
    p.set("uStep", float(step));
    p.set("uTermination", float(scene.render.terminationOpacity));
    p.set("uBackground", glm::vec3(scene.render.background));
    glProgramUniform1ui(p.id(), p.location("uJitterSeed"), scene.render.jitterSeed);
    p.set("uMaxSteps", 16384);

    for (std::size_t i = 0; i < frame.volumes.size(); ++i) {
        const VolumeAtPhase& v = frame.volumes[i];
        const VolumeLayer& layer = scene.volumes[v.layer];
        const ResidentSequence& resident = gpu.volume(layer);
        resident.frame(v.frames.a).bind(GLuint(PC_UNIT_VOLUME_A + i));
        resident.frame(v.frames.b).bind(GLuint(PC_UNIT_VOLUME_B + i));
        p.set(at("uTextureFromWorld", i), glm::mat4(v.textureFromWorld));
        p.set(at("uTfFromTexel", i), glm::vec2(transferFromTexel(layer)));
        p.set(at("uOpacityExponent", i), float(step / layer.transferFunction.unitDistanceMm));
        p.set(at("uVolumeOpacity", i), float(layer.opacity));
        p.set(at("uVolumeBlend", i), float(v.frames.weight));
        p.set(at("uTransferRow", i), (float(v.layer) + 0.5f) / float(PC_MAX_VOLUMES));
    }
    gpu.transferFunctions().bind(PC_UNIT_TRANSFER);
    for (std::size_t i = 0; i < frame.planes.size(); ++i) {
        const PlaneAtPhase& pl = frame.planes[i];
        const PlaneLayer& layer = scene.planes[pl.layer];
        const ResidentSequence& resident = gpu.plane(layer);
        resident.frame(pl.frames.a).bind(GLuint(PC_UNIT_PLANE_A + i));
        resident.frame(pl.frames.b).bind(GLuint(PC_UNIT_PLANE_B + i));
        p.set(at("uPlaneFromWorld", i), glm::mat4(planeFromWorld(pl.worldFromTexture)));
        p.set(at("uPlaneWindow", i), glm::vec2(planeWindowTransform(layer)));
        p.set(at("uPlaneOpacity", i), float(layer.opacity));
        p.set(at("uPlaneColourMap", i), layer.images->components >= 3 ? -1 : int(layer.colorMap));
        p.set(at("uPlaneBlend", i), float(pl.frames.weight));
    }
    const std::vector<glm::vec4> clips = activeClipPlanes(scene);
    for (std::size_t i = 0; i < clips.size(); ++i) p.set(at("uClipPlanes", i), clips[i]);
    if (scene.cropBox.enabled) {
        p.set("uCropLo", glm::vec3(scene.cropBox.lo));
        p.set("uCropHi", glm::vec3(scene.cropBox.hi));
    }

    p.use();
    vao_.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

RgbaImage RayCaster::render(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu, ivec2 size) {
    // One offscreen target, reused while the size stays (movie frames, phase after phase).
    if (!offscreen_ || offscreen_->width() != size.x || offscreen_->height() != size.y)
        offscreen_ = std::make_unique<gl::Framebuffer>(size.x, size.y);
    GLint previous = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    glGetIntegerv(GL_VIEWPORT, viewport);
    offscreen_->bindForDrawing();
    draw(scene, frame, gpu, size);
    RgbaImage image = offscreen_->read();
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    return image;
}

}  // namespace phasecast::render
