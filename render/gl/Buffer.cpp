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

void Buffer::write(const void* data, std::size_t bytes, std::size_t offset) {
    glNamedBufferSubData(object_.id(), GLintptr(offset), GLsizeiptr(bytes), data);
}

void Buffer::read(void* data, std::size_t bytes, std::size_t offset) const {
    // Shader writes (atomic counters in storage buffers) must land before the copy.
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glGetNamedBufferSubData(object_.id(), GLintptr(offset), GLsizeiptr(bytes), data);
}

}  // namespace phasecast::render::gl
