// Immutable-storage textures (glTextureStorage*): 1D transfer functions, 2D plane frames, 3D
// volume frames. Uploaded once; binding to a unit is the only per-frame operation.
#pragma once

#include "render/gl/Object.h"

#include <cstddef>

namespace phasecast::render::gl {

class Buffer;

class Texture {
public:
    Texture() = default;
    ~Texture();
    Texture(Texture&& other) noexcept;
    Texture& operator=(Texture&& other) noexcept;
    static Texture create1D(GLenum internalFormat, int width);
    static Texture create2D(GLenum internalFormat, int width, int height);
    static Texture create3D(GLenum internalFormat, int width, int height, int depth);

    void upload1D(GLenum format, GLenum type, const void* data);
    void upload2D(GLenum format, GLenum type, const void* data);
    void upload3D(GLenum format, GLenum type, const void* data);
    // Slices [z, z + depth) of a 3D texture: one frame's part of a stack of frames.
    void upload3DSlices(int z, int depth, GLenum format, GLenum type, const void* data);
    // The whole 3D texture from `offset` bytes into a pixel-unpack buffer: the copy runs on the
    // GPU's DMA engine, and the call returns at once.
    void upload3DFrom(const Buffer& buffer, std::size_t offset, GLenum format, GLenum type);
    // Linear filtering, clamp to edge on every axis.
    void setLinearClamp();
    void setNearestClamp();
    void bind(GLuint unit) const { glBindTextureUnit(unit, object_.id()); }
    // The texture's bindless handle (GL_ARB_bindless_texture), made resident on first use and
    // non-resident when the texture goes. Its sampling state is fixed from then on: set the
    // filtering first.
    GLuint64 residentHandle() const;

    GLuint id() const { return object_.id(); }
    explicit operator bool() const { return bool(object_); }
    int width() const { return w_; }
    int height() const { return h_; }
    int depth() const { return d_; }
    std::size_t bytes() const { return bytes_; }

private:
    Texture(GLenum target, GLenum internalFormat, int w, int h, int d);
    Object<TextureKind> object_;
    GLenum target_ = 0;
    int w_ = 0, h_ = 0, d_ = 0;
    std::size_t bytes_ = 0;
    mutable GLuint64 handle_ = 0;
};

// Bytes per texel of the sized internal formats phasecast uses.
std::size_t bytesPerTexel(GLenum internalFormat);

}  // namespace phasecast::render::gl
