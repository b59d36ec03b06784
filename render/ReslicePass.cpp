#include "render/ReslicePass.h"

#include "fusion/PlaneTexels.h"
#include "fusion/VolumeTexels.h"
#include "render/Bindings.h"

#include <epoxy/gl.h>

#include <stdexcept>

namespace phasecast::render {

using namespace fusion;

static_assert(MaxSliceLines == PC_MAX_VIEW_LINES, "slice line limit must match the shader");

namespace {
std::string at(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

// gray = texel * x + y: the window [lo, hi] of physical values on the texel the GPU reads
// (fusion/VolumeTexels.h: physical = texel * normalizedMax * slope + intercept).
glm::vec2 windowFromTexel(const VolumeSequence& s, double lo, double hi) {
    const double span = hi > lo ? hi - lo : 1.0;
    return {float(normalizedMax(s.scalarType) * s.rescaleSlope / span), float((s.rescaleIntercept - lo) / span)};
}

bool blends(const Scene& scene, const SceneFrame& frame, const SliceDrawing& d) {
    bool blend = false;
    for (const auto& v : d.volumes) blend |= scene.volumes[frame.volumes[v.inFrame].layer].interpolateTime;
    if (d.plane) blend |= scene.planes[frame.planes[d.plane->inFrame].layer].interpolateTime;
    return blend;
}
}  // namespace

void ReslicePass::setTextureAccess(TextureAccess access) { access_.set(access); }
TextureAccess ReslicePass::textureAccess() { return access_.get(); }

std::vector<std::string> ReslicePass::variantDefines(const Scene& scene, const SceneFrame& frame, const SliceDrawing& d,
                                                     TextureAccess access) {
    std::vector<std::string> defines{"NUM_VOLUMES " + std::to_string(d.volumes.size())};
    if (!d.volumes.empty()) {
        std::string modes;
        for (const auto& v : d.volumes) modes += (modes.empty() ? "" : ",") + std::to_string(int(v.style.mode));
        defines.push_back("VOLUME_MODES " + modes);
    }
    if (d.plane) {
        defines.push_back("PLANE_OVERLAY");
        defines.push_back("PLANE_MODE " + std::to_string(int(d.plane->style.mode)));
    }
    if (blends(scene, frame, d)) defines.push_back("TEMPORAL_BLEND");
    if (access == TextureAccess::Bindless) defines.push_back("BINDLESS");
    return defines;
}

const gl::Program& ReslicePass::program(const std::vector<std::string>& defines) {
    std::string key;
    for (const auto& d : defines) key += d + ";";
    auto it = programs_.find(key);
    if (it == programs_.end()) it = programs_.emplace(key, gl::Program::buildCompute("reslice.comp", defines)).first;
    return it->second;
}

void ReslicePass::draw(const Scene& scene, const SceneFrame& frame, const GpuScene& gpu, const SliceDrawing& d,
                       const gl::Framebuffer& target, ViewRect rect) {
    if (d.geometry.size != rect.size) throw std::invalid_argument("reslice: the drawing was made for another size");
    if (d.volumes.size() > PC_MAX_VOLUMES) throw std::invalid_argument("reslice: too many volumes");
    const TextureAccess access = textureAccess();
    const gl::Program& p = program(variantDefines(scene, frame, d, access));
    const SliceGeometry& g = d.geometry;
    glProgramUniform2i(p.id(), p.location("uViewport"), rect.size.x, rect.size.y);
    glProgramUniform2i(p.id(), p.location("uViewportOrigin"), rect.origin.x, rect.origin.y);
    p.set("uCorner", glm::vec3(g.topLeftCorner()));
    p.set("uStepRight", glm::vec3(g.stepRight()));
    p.set("uStepDown", glm::vec3(g.stepDown()));
    p.set("uMmPerPixel", float(g.mmPerPixel));
    p.set("uBackground", glm::vec3(d.background));
    p.set("uLineCount", int(d.lines.size()));
    p.set("uLineHalfWidth", float(d.lineHalfWidth));
    for (std::size_t k = 0; k < d.lines.size(); ++k) {
        const PixelSegment& s = d.lines[k].segment;
        p.set(at("uLines", k), glm::vec4(float(s.a.x), float(s.a.y), float(s.b.x), float(s.b.y)));
        p.set(at("uLineColours", k), glm::vec3(d.lines[k].colour));
    }
    for (std::size_t i = 0; i < d.volumes.size(); ++i) {
        const SliceVolume& v = d.volumes[i];
        const VolumeAtPhase& at_ = frame.volumes[v.inFrame];
        const VolumeLayer& layer = scene.volumes[at_.layer];
        // Through volumeFrame: a frame still arriving (or streaming) is drawn from the nearest in.
        useTexture(p, access, at("uVolumeA", i), GLuint(PC_UNIT_VOLUME_A + i), *gpu.volumeFrame(layer, at_.frames.a).texture);
        useTexture(p, access, at("uVolumeB", i), GLuint(PC_UNIT_VOLUME_B + i), *gpu.volumeFrame(layer, at_.frames.b).texture);
        p.set(at("uTextureFromWorld", i), glm::mat4(at_.textureFromWorld));
        p.set(at("uVolumeWindow", i), windowFromTexel(*layer.sequence, v.windowLo, v.windowHi));
        p.set(at("uVolumeColourMap", i), int(v.style.colorMap));
        p.set(at("uVolumeOpacity", i), float(v.style.opacity));
        p.set(at("uVolumeParam", i), float(v.modeParameter));
        p.set(at("uVolumeBlend", i), float(at_.frames.weight));
    }
    if (d.plane) {
        const PlaneAtPhase& pl = frame.planes[d.plane->inFrame];
        const PlaneLayer& layer = scene.planes[pl.layer];
        useTexture(p, access, "uPlaneA", PC_UNIT_PLANE_A, gpu.planeFrame(layer, pl.frames.a));
        useTexture(p, access, "uPlaneB", PC_UNIT_PLANE_B, gpu.planeFrame(layer, pl.frames.b));
        p.set("uPlaneFromWorld", glm::mat4(planeFromWorld(pl.worldFromTexture)));
        p.set("uPlaneWindow", glm::vec2(planeWindowTransform(layer)));
        p.set("uPlaneColourMap", layer.images->components >= 3 ? -1 : int(layer.colorMap));
        p.set("uPlaneOpacity", float(d.plane->style.opacity));
        p.set("uPlaneParam", float(d.plane->modeParameter));
        p.set("uPlaneBlend", float(pl.frames.weight));
    }
    target.bindAsImage(PC_IMAGE_OUTPUT);
    p.dispatchCovering(rect.size);
}

}  // namespace phasecast::render
