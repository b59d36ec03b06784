#include "render/gl/Program.h"

#include "render/ShaderPreprocessor.h"
#include "render/ShaderSources.h"

#include <regex>

namespace phasecast::render::gl {

namespace {

std::string infoLog(GLuint id, bool program) {
    GLint len = 0;
    program ? glGetProgramiv(id, GL_INFO_LOG_LENGTH, &len) : glGetShaderiv(id, GL_INFO_LOG_LENGTH, &len);
    std::string log(std::size_t(std::max(len, 1)), '\0');
    program ? glGetProgramInfoLog(id, len, nullptr, log.data()) : glGetShaderInfoLog(id, len, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

// The names of the uniforms (not blocks) `text` declares, in every branch of its #ifs: the
// names a caller may set, active in this variant or not.
std::unordered_set<std::string> declaredUniforms(const std::string& text) {
    static const std::regex declaration(R"(\buniform\s+(?:\w+\s+)+?(\w+)\s*[\[;])");
    std::unordered_set<std::string> names;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), declaration); it != std::sregex_iterator(); ++it)
        names.insert((*it)[1].str());
    return names;
}

Object<ShaderKind> compile(GLenum stage, const std::string& file, const std::vector<std::string>& defines,
                           std::unordered_set<std::string>& declared) {
    const ExpandedShader src = expandShader(file, loadShaderSource, defines);
    declared = declaredUniforms(src.text);
    auto shader = Object<ShaderKind>::wrap(glCreateShader(stage));
    const char* text = src.text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = 0;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (!ok) throw ShaderError("compiling " + file + " failed:\n" + src.mapLog(infoLog(shader.id(), false)));
    return shader;
}

}  // namespace

Program Program::buildCompute(const std::string& computeFile, const std::vector<std::string>& defines) {
    std::unordered_set<std::string> declared;
    Object<ShaderKind> cs = compile(GL_COMPUTE_SHADER, computeFile, defines, declared);
    Program p = link({cs.id()}, computeFile);
    p.declared_ = std::move(declared);
    return p;
}

ivec3 Program::workGroupSize() const {
    GLint size[3] = {1, 1, 1};
    glGetProgramiv(id(), GL_COMPUTE_WORK_GROUP_SIZE, size);
    return {size[0], size[1], size[2]};
}

void Program::dispatchCovering(ivec2 extent) const {
    const ivec3 g = workGroupSize();
    use();
    glDispatchCompute(GLuint((extent.x + g.x - 1) / g.x), GLuint((extent.y + g.y - 1) / g.y), 1);
}

Program Program::link(std::initializer_list<GLuint> shaders, const std::string& what) {
    Program p;
    p.name_ = what;
    p.object_ = Object<ProgramKind>::wrap(glCreateProgram());
    for (GLuint s : shaders) glAttachShader(p.id(), s);
    glLinkProgram(p.id());
    GLint ok = 0;
    glGetProgramiv(p.id(), GL_LINK_STATUS, &ok);
    if (!ok) throw ShaderError("linking " + what + " failed:\n" + infoLog(p.id(), true));
    for (GLuint s : shaders) glDetachShader(p.id(), s);

    GLint count = 0, maxLen = 0;
    glGetProgramiv(p.id(), GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(p.id(), GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLen);
    std::string name(std::size_t(std::max(maxLen, 1)), '\0');
    for (GLint i = 0; i < count; ++i) {
        GLsizei len = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(p.id(), GLuint(i), maxLen, &len, &size, &type, name.data());
        std::string n(name.data(), std::size_t(len));
        const GLint loc = glGetUniformLocation(p.id(), n.c_str());
        // Arrays report "name[0]"; record each element so that "name[3]" resolves too.
        const auto bracket = n.find("[0]");
        if (bracket != std::string::npos && size > 1) {
            const std::string base = n.substr(0, bracket);
            const std::string rest = n.substr(bracket + 3);
            for (GLint e = 0; e < size; ++e) {
                const std::string element = base + "[" + std::to_string(e) + "]" + rest;
                p.locations_[element] = glGetUniformLocation(p.id(), element.c_str());
            }
        }
        p.locations_[n] = loc;
    }
    return p;
}

GLint Program::location(const std::string& name) const {
    const auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    if (!declared_.count(name.substr(0, name.find('['))))
        throw ShaderError(name_ + " declares no uniform \"" + name + "\"");
    return -1;
}

void Program::requireBlock(const std::string& block, GLuint binding, std::size_t bytes, GLenum interface) const {
    const std::string what = (interface == GL_SHADER_STORAGE_BLOCK ? "storage block \"" : "uniform block \"") + block + "\"";
    const GLuint index = glGetProgramResourceIndex(id(), interface, block.c_str());
    if (index == GL_INVALID_INDEX) throw ShaderError(name_ + " has no " + what);
    const GLenum props[2] = {GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE};
    GLint values[2] = {-1, -1};
    glGetProgramResourceiv(id(), interface, index, 2, props, 2, nullptr, values);
    if (values[0] != GLint(binding))
        throw ShaderError(name_ + ": " + what + " is bound to " + std::to_string(values[0]) + ", expected " +
                          std::to_string(binding));
    // Drivers may round a block's size up to 16 bytes (Mesa does for std430 storage).
    if (values[1] < GLint(bytes) || values[1] > GLint((bytes + 15) / 16 * 16))
        throw ShaderError(name_ + ": " + what + " holds " + std::to_string(values[1]) + " bytes, the C++ side " +
                          std::to_string(bytes));
}

void Program::set(const std::string& n, int v) const { glProgramUniform1i(id(), location(n), v); }
void Program::set(const std::string& n, float v) const { glProgramUniform1f(id(), location(n), v); }
void Program::set(const std::string& n, const glm::vec2& v) const { glProgramUniform2fv(id(), location(n), 1, &v[0]); }
void Program::set(const std::string& n, const glm::vec3& v) const { glProgramUniform3fv(id(), location(n), 1, &v[0]); }
void Program::set(const std::string& n, const glm::vec4& v) const { glProgramUniform4fv(id(), location(n), 1, &v[0]); }
void Program::set(const std::string& n, const glm::mat3& v) const {
    glProgramUniformMatrix3fv(id(), location(n), 1, GL_FALSE, &v[0][0]);
}
void Program::set(const std::string& n, const glm::mat4& v) const {
    glProgramUniformMatrix4fv(id(), location(n), 1, GL_FALSE, &v[0][0]);
}

}  // namespace phasecast::render::gl
