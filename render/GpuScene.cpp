#include "render/GpuScene.h"

#include "fusion/PlaneTexels.h"
#include "render/Bindings.h"

#include <set>
#include <stdexcept>

namespace phasecast::render {

using namespace fusion;

ResidentSequence::Format ResidentSequence::volumeFormat(ScalarType type) {
    switch (type) {
    case ScalarType::UInt8: return {GL_R8, GL_RED, GL_UNSIGNED_BYTE};
    case ScalarType::Int8: return {GL_R8_SNORM, GL_RED, GL_BYTE};
    case ScalarType::UInt16: return {GL_R16, GL_RED, GL_UNSIGNED_SHORT};
    case ScalarType::Int16: return {GL_R16_SNORM, GL_RED, GL_SHORT};
    case ScalarType::Float32: return {GL_R32F, GL_RED, GL_FLOAT};
    }
    throw std::invalid_argument("unknown scalar type");
}

ResidentSequence ResidentSequence::volume(const VolumeSequence& s) {
    if (s.components != 1) throw std::invalid_argument("volume layers need one scalar component per voxel");
    const Format f = volumeFormat(s.scalarType);
    const ivec3 d = s.geometry.dims;
    ResidentSequence r;
    r.frames_.reserve(s.frameCount());
    for (std::size_t k = 0; k < s.frameCount(); ++k) {
        gl::Texture t = gl::Texture::create3D(f.internal, d.x, d.y, d.z);
        t.upload3D(f.format, f.type, s.frames[k]->data());
        t.setLinearClamp();
        r.frames_.push_back(std::move(t));
    }
    return r;
}

ResidentSequence ResidentSequence::plane(const PlaneLayer& layer) {
    const VolumeSequence& images = *layer.images;
    ResidentSequence r;
    for (std::size_t k = 0; k < images.frameCount(); ++k) {
        const PlaneTexels texels = planeTexels(images, k, layer.sector, layer.fan);
        // Gray frames at 16 bits with the sector mask beside (RG16), colour frames RGBA8.
        gl::Texture t = gl::Texture::create2D(texels.colour ? GL_RGBA8 : GL_RG16, texels.width, texels.height);
        if (texels.colour) t.upload2D(GL_RGBA, GL_UNSIGNED_BYTE, texels.rgba.data());
        else t.upload2D(GL_RG, GL_UNSIGNED_SHORT, texels.valueMask.data());
        t.setLinearClamp();
        r.frames_.push_back(std::move(t));
    }
    return r;
}

std::size_t ResidentSequence::bytes() const {
    std::size_t b = 0;
    for (const auto& t : frames_) b += t.bytes();
    return b;
}

GpuScene::GpuScene() {
    transfer_ = gl::Texture::create2D(GL_RGBA16F, PC_TF_SIZE, PC_MAX_VOLUMES);
    transfer_.setLinearClamp();
}

void GpuScene::sync(const Scene& scene, const UploadProgress& progress) {
    if (scene.volumes.size() > PC_MAX_VOLUMES)
        throw std::invalid_argument("a scene holds at most " + std::to_string(PC_MAX_VOLUMES) + " volume layers");
    if (scene.planes.size() > PC_MAX_PLANES)
        throw std::invalid_argument("a scene holds at most " + std::to_string(PC_MAX_PLANES) + " plane layers");
    std::size_t total = 0, done = 0;
    for (const auto& v : scene.volumes)
        if (v.sequence && !volumes_.count(v.sequence.get())) total += v.sequence->frameCount();
    for (const auto& p : scene.planes)
        if (p.images && !planes_.count(planeTexelKey(p))) total += p.images->frameCount();

    std::set<const VolumeSequence*> keepVolumes;
    std::set<std::string> keepPlanes;
    for (const auto& v : scene.volumes) {
        if (!v.sequence) continue;
        keepVolumes.insert(v.sequence.get());
        if (volumes_.count(v.sequence.get())) continue;
        volumes_.emplace(v.sequence.get(), Resident{v.sequence, ResidentSequence::volume(*v.sequence)});
        uploads_ += v.sequence->frameCount();
        done += v.sequence->frameCount();
        if (progress) progress(done, total);
    }
    for (const auto& p : scene.planes) {
        if (!p.images) continue;
        const std::string key = planeTexelKey(p);
        keepPlanes.insert(key);
        if (planes_.count(key)) continue;
        planes_.emplace(key, Resident{p.images, ResidentSequence::plane(p)});
        uploads_ += p.images->frameCount();
        done += p.images->frameCount();
        if (progress) progress(done, total);
    }
    std::erase_if(volumes_, [&](const auto& e) { return !keepVolumes.count(e.first); });
    std::erase_if(planes_, [&](const auto& e) { return !keepPlanes.count(e.first); });

    std::vector<glm::vec4> rows(std::size_t(PC_TF_SIZE) * PC_MAX_VOLUMES, glm::vec4(0.0f));
    for (std::size_t i = 0; i < scene.volumes.size(); ++i) {
        const VolumeLayer& layer = scene.volumes[i];
        const std::vector<glm::vec4> table = layer.transferFunction.marchTable(layer.opacity, scene.stepMm());
        std::copy(table.begin(), table.end(), rows.begin() + std::ptrdiff_t(i * PC_TF_SIZE));
    }
    // Only when a transfer function, a layer opacity or the step changed: playback itself
    // uploads nothing.
    if (rows != transferRows_) {
        transfer_.upload2D(GL_RGBA, GL_FLOAT, rows.data());
        transferRows_ = std::move(rows);
    }
}

const ResidentSequence& GpuScene::volume(const VolumeLayer& layer) const { return volumes_.at(layer.sequence.get()).textures; }
const ResidentSequence& GpuScene::plane(const PlaneLayer& layer) const {
    return planes_.at(planeTexelKey(layer)).textures;
}

void GpuScene::overwriteVolumeFrame(const VolumeLayer& layer, std::size_t frame, const void* data) {
    const ResidentSequence::Format f = ResidentSequence::volumeFormat(layer.sequence->scalarType);
    // The texture object stays; only its storage contents are replaced.
    volumes_.at(layer.sequence.get()).textures.frame(frame).upload3D(f.format, f.type, data);
    ++uploads_;
}

std::size_t GpuScene::gpuBytes() const {
    std::size_t b = transfer_.bytes();
    for (const auto& [k, v] : volumes_) b += v.textures.bytes();
    for (const auto& [k, v] : planes_) b += v.textures.bytes();
    return b;
}

}  // namespace phasecast::render
