// Lets VTK 9.1 render on an EGL context. Debian's VTK links the system GLEW, built for GLX:
// its glewInit() loads every GL entry point (through GLVND, which serves EGL contexts as well)
// and then fails with GLEW_ERROR_NO_GLX_DISPLAY, because there is no X display to ask for GLX
// extensions. VTK treats that as "no OpenGL". This definition, in the executable, comes before
// libGLEW's in symbol lookup: it calls the real glewInit and accepts that one error, so VTK
// goes on with the loaded entry points. Any other error still fails.
#include <GL/glew.h>

#include <dlfcn.h>

extern "C" GLenum GLEWAPIENTRY glewInit(void) {
    using GlewInit = GLenum (*)(void);
    static const auto real = reinterpret_cast<GlewInit>(dlsym(RTLD_NEXT, "glewInit"));
    if (!real) return GLEW_ERROR_NO_GL_VERSION;
    const GLenum status = real();
    return status == GLEW_ERROR_NO_GLX_DISPLAY ? GLEW_OK : status;
}
