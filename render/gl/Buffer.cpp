#include "render/gl/Buffer.h"

namespace phasecast::render::gl {

Buffer Buffer::create(std::size_t bytes) {
    Buffer b;
    GLuint id = 0;
    glCreateBuffers(1, &id);
    b.object_ = Object<BufferKind>::wrap(id);
    b.bytes_ = bytes;
    glNamedBufferStorage(id, GLsizeiptr(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
    return b;
}

Buffer Buffer::createMapped(std::size_t bytes) {
    Buffer b;
    GLuint id = 0;
    glCreateBuffers(1, &id);
    b.object_ = Object<BufferKind>::wrap(id);
    b.bytes_ = bytes;
    const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    // Client storage: the staging frames live in host memory, not in the GPU's budget.
    glNamedBufferStorage(id, GLsizeiptr(bytes), nullptr, flags | GL_CLIENT_STORAGE_BIT);
    b.mapped_ = static_cast<std::byte*>(glMapNamedBufferRange(id, 0, GLsizeiptr(bytes), flags));
    return b;
}

void Buffer::write(const void* data, std::size_t bytes, std::size_t offset) {
    glNamedBufferSubData(object_.id(), GLintptr(offset), GLsizeiptr(bytes), data);
}

void Buffer::read(void* data, std::size_t bytes, std::size_t offset) const {
    // Shader writes (atomic counters in storage buffers) must land before the copy.
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glGetNamedBufferSubData(object_.id(), GLintptr(offset), GLsizeiptr(bytes), data);
}

}  // namespace phasecast::render::gl
