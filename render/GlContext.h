// An OpenGL 4.5 core context: headless through EGL (the device platform first, preferring a
// hardware device over Mesa's software one; Mesa's surfaceless platform as fallback), or the
// one a GLFW window made current. Failure throws ContextError (exit code 4 in the command).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace phasecast::render {

class ContextError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class HeadlessContext {
public:
    // Creates the context and makes it current on this thread.
    static std::unique_ptr<HeadlessContext> create();
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void makeCurrent() const;
    // How it was made, e.g. "EGL device 0 (EGL_NV_device_cuda)".
    const std::string& description() const { return description_; }

private:
    HeadlessContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string description_;
};

// GL_RENDERER / GL_VERSION of the current context.
std::string glRendererString();
std::string glVersionString();
// Throws ContextError unless the current context is at least OpenGL 4.5.
void requireGl45();
// An eglGetError() code as the EGL specification writes it: "0x3003 (EGL_BAD_ALLOC)"; a code
// outside the specification's table is the number alone, in hexadecimal.
std::string eglErrorText(int error);

}  // namespace phasecast::render
