// A buffer object with immutable storage (glNamedBufferStorage): shader-storage counters and
// other small GPU-written data read back by the host, uniform blocks (the march's parameters).
#pragma once

#include "render/gl/Object.h"

#include <cstddef>

namespace phasecast::render::gl {

class Buffer {
public:
    Buffer() = default;
    // `bytes` of storage the host may overwrite (glNamedBufferSubData) and read back.
    static Buffer create(std::size_t bytes);
    // `bytes` of staging memory mapped persistently and coherently for writing: any thread may
    // fill mapped(); the GL thread then uploads from it as a pixel-unpack buffer (DMA).
    static Buffer createMapped(std::size_t bytes);
    std::byte* mapped() const { return mapped_; }
    GLuint id() const { return object_.id(); }

    void bindStorage(GLuint index) const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, object_.id()); }
    void bindUniform(GLuint index) const { glBindBufferBase(GL_UNIFORM_BUFFER, index, object_.id()); }
    void write(const void* data, std::size_t bytes, std::size_t offset = 0);
    void read(void* data, std::size_t bytes, std::size_t offset = 0) const;
    std::size_t bytes() const { return bytes_; }
    explicit operator bool() const { return bool(object_); }

private:
    Object<BufferKind> object_;
    std::size_t bytes_ = 0;
    std::byte* mapped_ = nullptr;
};

}  // namespace phasecast::render::gl
