#include "render/SceneFit.h"

#include "render/GlContext.h"
#include "render/GpuScene.h"

#include <epoxy/gl.h>

#include <string>

namespace phasecast::render {

namespace {

std::string mib(std::uint64_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB"; }

std::string dimsText(const ivec3& d) { return std::to_string(d.x) + " x " + std::to_string(d.y) + " x " + std::to_string(d.z); }

}  // namespace

std::uint64_t sceneTextureBytes(const fusion::Scene& scene) {
    std::uint64_t bytes = 0;
    for (const auto& v : scene.volumes)
        if (v.sequence)
            bytes += std::uint64_t(v.sequence->geometry.voxelCount()) * fusion::bytesPerScalar(v.sequence->scalarType) *
                     v.sequence->frameCount();
    for (const auto& p : scene.planes)
        if (p.images)
            bytes += std::uint64_t(p.images->geometry.dims.x) * std::uint64_t(p.images->geometry.dims.y) * 4u * p.images->frameCount();
    return bytes;
}

std::uint64_t minimumTextureBytes(const fusion::Scene& scene) {
    std::uint64_t bytes = 0;
    for (const auto& v : scene.volumes)
        if (v.sequence)
            bytes += std::uint64_t(v.sequence->geometry.voxelCount()) * fusion::bytesPerScalar(v.sequence->scalarType) *
                     std::min<std::uint64_t>(2, v.sequence->frameCount());
    for (const auto& p : scene.planes)
        if (p.images)
            bytes += std::uint64_t(p.images->geometry.dims.x) * std::uint64_t(p.images->geometry.dims.y) * 4u * p.images->frameCount();
    return bytes;
}

void checkSceneFitsGpu(const fusion::Scene& scene) {
    GLint max3d = 0, max2d = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max2d);
    for (const auto& v : scene.volumes) {
        if (!v.sequence) continue;
        const ivec3 d = v.sequence->geometry.dims;
        if (max3d > 0 && (d.x > max3d || d.y > max3d || d.z > max3d))
            throw ContextError("the volume \"" + v.name + "\" (" + dimsText(d) + " voxels) does not fit a 3D texture: " +
                                       glRendererString() + " takes at most " + std::to_string(max3d) +
                                       " per axis (GL_MAX_3D_TEXTURE_SIZE)");
    }
    for (const auto& p : scene.planes) {
        if (!p.images) continue;
        const ivec3 d = p.images->geometry.dims;
        if (max2d > 0 && (d.x > max2d || d.y > max2d))
            throw ContextError("the plane \"" + p.name + "\" (" + std::to_string(d.x) + " x " + std::to_string(d.y) +
                                       " pixels) does not fit a 2D texture: at most " + std::to_string(max2d) +
                                       " per axis (GL_MAX_TEXTURE_SIZE)");
    }
    // Sequences over the GPU budget stream through a ring of two frames at least (render/
    // FrameRing): what must fit is that ring for every volume, and the planes.
    const std::uint64_t needed = minimumTextureBytes(scene), available = GpuScene::reportedFreeBytes();
    if (available > 0 && needed > available)
        throw ContextError("the scene needs at least " + mib(needed) + " of GPU memory (two frames of each volume, "
                                   "streamed, and every plane frame); " + glRendererString() + " has " +
                                   mib(available) + " free");
}

void checkUploadSucceeded(const fusion::Scene& scene) {
    bool outOfMemory = false;
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) outOfMemory = outOfMemory || e == GL_OUT_OF_MEMORY;
    if (outOfMemory)
        throw ContextError("the GPU ran out of memory uploading the scene's frames (" + mib(sceneTextureBytes(scene)) +
                                   " of textures on " + glRendererString() + ")");
}

}  // namespace phasecast::render
