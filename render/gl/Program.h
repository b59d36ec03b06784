// A linked GLSL program built from shader files by name (through the #include expander), with
// uniform locations looked up once at link time. Compile and link errors throw ShaderError with
// the driver's log mapped back to file and line. Every name a caller uses is checked: a uniform
// the source does not declare, or a block the program lacks or binds elsewhere, is a
// ShaderError naming it and the program, never a silent no-op.
#pragma once

#include "fusion/Math.h"
#include "render/gl/Object.h"

#include <initializer_list>
#include <string>
#include <unordered_map>
#include <unordered_set>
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
    // -1 when the uniform is declared but inactive in this variant (optimized away, or in a part
    // the variant's defines leave out): setting it is then a no-op. ShaderError when the source
    // declares no uniform of that name (a misspelling).
    GLint location(const std::string& name) const;
    // Checks that the program has the uniform block (or, with GL_SHADER_STORAGE_BLOCK, the
    // storage block) `block`, bound to `binding`, of `bytes` (the C++ data bound to it):
    // ShaderError naming the block and the program otherwise.
    void requireBlock(const std::string& block, GLuint binding, std::size_t bytes,
                      GLenum interface = GL_UNIFORM_BLOCK) const;
    const std::string& name() const { return name_; }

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
    std::string name_;
    std::unordered_map<std::string, GLint> locations_;
    std::unordered_set<std::string> declared_;  // uniforms the expanded source declares, any variant
};

}  // namespace phasecast::render::gl
