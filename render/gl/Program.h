// A linked GLSL program built from shader files by name (through the #include expander), with
// uniform locations looked up once at link time. Compile and link errors throw ShaderError with
// the driver's log mapped back to file and line.
#pragma once

#include "fusion/Math.h"
#include "render/gl/Object.h"

#include <initializer_list>
#include <string>
#include <unordered_map>
#include <vector>

namespace phasecast::render::gl {

class Program {
public:
    Program() = default;
    // A compute program (every per-pixel pass: the march, reslices, overlays).
    static Program buildCompute(const std::string& computeFile, const std::vector<std::string>& defines);
    // The local work-group size the linked compute program declares.
    ivec3 workGroupSize() const;
    // Dispatches enough groups to cover `extent` invocations in x and y.
    void dispatchCovering(ivec2 extent) const;

    void use() const { glUseProgram(object_.id()); }
    // -1 when the uniform is absent or optimized away (setting it is then a no-op).
    GLint location(const std::string& name) const;

    void set(const std::string& name, int v) const;
    void set(const std::string& name, float v) const;
    void set(const std::string& name, const glm::vec2& v) const;
    void set(const std::string& name, const glm::vec3& v) const;
    void set(const std::string& name, const glm::vec4& v) const;
    void set(const std::string& name, const glm::mat3& v) const;
    void set(const std::string& name, const glm::mat4& v) const;
    GLuint id() const { return object_.id(); }

private:
    static Program link(std::initializer_list<GLuint> shaders, const std::string& what);
    Object<ProgramKind> object_;
    std::unordered_map<std::string, GLint> locations_;
};

}  // namespace phasecast::render::gl
