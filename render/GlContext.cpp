#include "render/GlContext.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace phasecast::render {

std::string eglErrorText(int error) {
    // EGL 1.5, section 3.1: EGL_SUCCESS and the errors after it, in order.
    static constexpr const char* Names[] = {"EGL_SUCCESS", "EGL_NOT_INITIALIZED", "EGL_BAD_ACCESS", "EGL_BAD_ALLOC",
                                            "EGL_BAD_ATTRIBUTE", "EGL_BAD_CONFIG", "EGL_BAD_CONTEXT",
                                            "EGL_BAD_CURRENT_SURFACE", "EGL_BAD_DISPLAY", "EGL_BAD_MATCH",
                                            "EGL_BAD_NATIVE_PIXMAP", "EGL_BAD_NATIVE_WINDOW", "EGL_BAD_PARAMETER",
                                            "EGL_BAD_SURFACE", "EGL_CONTEXT_LOST"};
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%X", unsigned(error));
    const int index = error - EGL_SUCCESS;
    if (index < 0 || index >= int(std::size(Names))) return hex;
    return std::string(hex) + " (" + Names[index] + ")";
}

namespace {

EGLContext createContextOn(EGLDisplay display, std::string& why) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        why = "eglInitialize failed";
        return EGL_NO_CONTEXT;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why = "no desktop OpenGL API";
        return EGL_NO_CONTEXT;
    }
    // A pbuffer-capable config where there is one; none at all for config-less contexts.
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                              EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, attribs, &config, 1, &count) || count < 1) config = nullptr;
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext ctx = eglCreateContext(display, config ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, contextAttribs);
    if (ctx == EGL_NO_CONTEXT) {
        why = "no OpenGL 4.5 core context (EGL error " + eglErrorText(eglGetError()) + ")";
        eglTerminate(display);
        return EGL_NO_CONTEXT;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        why = "cannot make the context current without a surface";
        eglDestroyContext(display, ctx);
        eglTerminate(display);
        return EGL_NO_CONTEXT;
    }
    return ctx;
}

}  // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create() {
    std::unique_ptr<HeadlessContext> c(new HeadlessContext);
    std::string failures;
    const bool hasDevices = epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration") ||
                            epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_base");
    if (hasDevices && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device")) {
        EGLint n = 0;
        eglQueryDevicesEXT(0, nullptr, &n);
        std::vector<EGLDeviceEXT> devices(std::size_t(std::max(n, 0)));
        if (n > 0) eglQueryDevicesEXT(n, devices.data(), &n);
        // Hardware devices first: Mesa's software device only when nothing else works.
        std::vector<std::pair<int, std::string>> order;
        for (int i = 0; i < n; ++i) {
            const char* ext = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
            const std::string e = ext ? ext : "";
            const bool software = e.find("EGL_MESA_device_software") != std::string::npos;
            order.emplace_back(software ? 1000 + i : i, e);
        }
        std::sort(order.begin(), order.end());
        if (const char* pick = std::getenv("PHASECAST_EGL_DEVICE")) {
            const int want = std::atoi(pick);
            order.erase(std::remove_if(order.begin(), order.end(), [&](auto& o) { return o.first % 1000 != want; }), order.end());
        }
        for (const auto& [key, ext] : order) {
            const int i = key % 1000;
            EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
            if (display == EGL_NO_DISPLAY) continue;
            std::string why;
            EGLContext ctx = createContextOn(display, why);
            if (ctx != EGL_NO_CONTEXT) {
                c->display_ = display;
                c->context_ = ctx;
                c->description_ = "EGL device " + std::to_string(i) + (ext.empty() ? "" : " (" + ext + ")");
                return c;
            }
            failures += "device " + std::to_string(i) + ": " + why + "; ";
        }
    }
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        std::string why;
        EGLContext ctx = display == EGL_NO_DISPLAY ? EGL_NO_CONTEXT : createContextOn(display, why);
        if (ctx != EGL_NO_CONTEXT) {
            c->display_ = display;
            c->context_ = ctx;
            c->description_ = "EGL surfaceless (Mesa)";
            return c;
        }
        failures += "surfaceless: " + why + "; ";
    }
    throw ContextError("no headless OpenGL 4.5 context through EGL: " + (failures.empty() ? std::string("no EGL device or surfaceless platform") : failures));
}

HeadlessContext::~HeadlessContext() {
    if (display_) {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_) eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
}

void HeadlessContext::makeCurrent() const {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) throw ContextError("eglMakeCurrent failed");
}

std::string glRendererString() {
    const auto* s = glGetString(GL_RENDERER);
    return s ? reinterpret_cast<const char*>(s) : "?";
}

std::string glVersionString() {
    const auto* s = glGetString(GL_VERSION);
    return s ? reinterpret_cast<const char*>(s) : "?";
}

void requireGl45() {
    if (epoxy_gl_version() < 45) throw ContextError("OpenGL 4.5 required, the context offers " + glVersionString());
}

}  // namespace phasecast::render
