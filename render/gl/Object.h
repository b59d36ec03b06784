// The move-only owner of one OpenGL object name, shared by every GL wrapper type. A default-
// constructed object is empty (usable before any context exists); destruction deletes the name
// through the kind's own delete call, so a buffer is never freed as a vertex array.
#pragma once

#include <epoxy/gl.h>

#include <utility>

namespace phasecast::render::gl {

template <typename Kind> class Object {
public:
    Object() = default;
    ~Object() { reset(); }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }

    // Takes ownership of an existing name.
    static Object wrap(GLuint id) { Object o; o.id_ = id; return o; }
    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    // Gives up ownership without deleting.
    GLuint release() { return std::exchange(id_, 0); }
    void reset() {
        if (id_) Kind::destroy(id_);
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

struct TextureKind { static void destroy(GLuint id) { glDeleteTextures(1, &id); } };
struct BufferKind { static void destroy(GLuint id) { glDeleteBuffers(1, &id); } };
struct FramebufferKind { static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); } };
struct RenderbufferKind { static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); } };
struct VertexArrayKind { static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); } };
struct QueryKind { static void destroy(GLuint id) { glDeleteQueries(1, &id); } };
struct ShaderKind { static void destroy(GLuint id) { glDeleteShader(id); } };
struct ProgramKind { static void destroy(GLuint id) { glDeleteProgram(id); } };

}  // namespace phasecast::render::gl
