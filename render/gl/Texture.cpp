#include "render/gl/Texture.h"

#include "render/GlContext.h"
#include "render/gl/Buffer.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace phasecast::render::gl {

std::size_t bytesPerTexel(GLenum f) {
    switch (f) {
    case GL_R8:
    case GL_R8_SNORM: return 1;
    case GL_R16:
    case GL_R16_SNORM:
    case GL_R16F: return 2;
    case GL_RGBA8:
    case GL_RG16:
    case GL_R32F: return 4;
    case GL_RGBA16F: return 8;
    case GL_RGBA32F: return 16;
    default: throw std::invalid_argument("bytesPerTexel: unlisted internal format");
    }
}

Texture::Texture(GLenum target, GLenum internalFormat, int w, int h, int d) : target_(target), w_(w), h_(h), d_(d) {
    // Refuse what the driver would refuse silently (an incomplete texture samples as black).
    GLint maxSize = 0;
    glGetIntegerv(target == GL_TEXTURE_3D ? GL_MAX_3D_TEXTURE_SIZE : GL_MAX_TEXTURE_SIZE, &maxSize);
    if (w > maxSize || h > maxSize || d > (target == GL_TEXTURE_3D ? maxSize : 1))
        throw render::ContextError("a texture of " + std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(d) +
                                   " exceeds this GPU's limit of " + std::to_string(maxSize) + " texels per side");
    while (glGetError() != GL_NO_ERROR) {
    }
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    object_ = Object<TextureKind>::wrap(id);
    bytes_ = std::size_t(w) * std::size_t(h) * std::size_t(d) * bytesPerTexel(internalFormat);
    if (target == GL_TEXTURE_1D) glTextureStorage1D(id, 1, internalFormat, w);
    else if (target == GL_TEXTURE_2D) glTextureStorage2D(id, 1, internalFormat, w, h);
    else glTextureStorage3D(id, 1, internalFormat, w, h, d);
    const GLenum error = glGetError();
    if (error == GL_OUT_OF_MEMORY)
        throw render::ContextError("out of GPU memory allocating a texture of " + std::to_string(bytes_ >> 20) + " MiB");
    if (error != GL_NO_ERROR) throw render::ContextError("texture storage failed (GL error 0x" + std::to_string(error) + ")");
}

Texture::~Texture() {
    if (handle_) glMakeTextureHandleNonResidentARB(handle_);
}

Texture::Texture(Texture&& o) noexcept
    : object_(std::move(o.object_)), target_(o.target_), w_(o.w_), h_(o.h_), d_(o.d_), bytes_(o.bytes_),
      handle_(std::exchange(o.handle_, 0)) {}

Texture& Texture::operator=(Texture&& o) noexcept {
    if (this != &o) {
        if (handle_) glMakeTextureHandleNonResidentARB(handle_);
        object_ = std::move(o.object_);
        target_ = o.target_, w_ = o.w_, h_ = o.h_, d_ = o.d_, bytes_ = o.bytes_;
        handle_ = std::exchange(o.handle_, 0);
    }
    return *this;
}

GLuint64 Texture::residentHandle() const {
    if (!handle_ && object_) {
        handle_ = glGetTextureHandleARB(id());
        if (!handle_) throw render::ContextError("no bindless handle for a texture (GL_ARB_bindless_texture)");
        glMakeTextureHandleResidentARB(handle_);
    }
    return handle_;
}

Texture Texture::create1D(GLenum f, int w) { return Texture(GL_TEXTURE_1D, f, w, 1, 1); }
Texture Texture::create2D(GLenum f, int w, int h) { return Texture(GL_TEXTURE_2D, f, w, h, 1); }
Texture Texture::create3D(GLenum f, int w, int h, int d) { return Texture(GL_TEXTURE_3D, f, w, h, d); }

void Texture::upload1D(GLenum format, GLenum type, const void* data) {
    glTextureSubImage1D(id(), 0, 0, w_, format, type, data);
}
void Texture::upload2D(GLenum format, GLenum type, const void* data) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(id(), 0, 0, 0, w_, h_, format, type, data);
}
void Texture::upload3D(GLenum format, GLenum type, const void* data) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage3D(id(), 0, 0, 0, 0, w_, h_, d_, format, type, data);
}

void Texture::upload3DSlices(int z, int depth, GLenum format, GLenum type, const void* data) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage3D(id(), 0, 0, 0, z, w_, h_, depth, format, type, data);
}
void Texture::upload3DFrom(const Buffer& buffer, std::size_t offset, GLenum format, GLenum type) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer.id());
    glTextureSubImage3D(id(), 0, 0, 0, 0, w_, h_, d_, format, type, reinterpret_cast<const void*>(offset));
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
}

void Texture::setLinearClamp() {
    glTextureParameteri(id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

void Texture::setNearestClamp() {
    setLinearClamp();
    glTextureParameteri(id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

}  // namespace phasecast::render::gl
