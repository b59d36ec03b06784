#include "render/TextureAccess.h"

#include "render/GlContext.h"

#include <cstdlib>
#include <cstring>

namespace phasecast::render {

bool hasBindlessTextures() { return epoxy_has_gl_extension("GL_ARB_bindless_texture"); }

TextureAccess preferredTextureAccess() {
    const char* units = std::getenv("PHASECAST_TEXTURE_UNITS");
    if (units && std::strcmp(units, "1") == 0) return TextureAccess::Units;
    return hasBindlessTextures() ? TextureAccess::Bindless : TextureAccess::Units;
}

void TextureAccessChoice::set(TextureAccess access) {
    if (access == TextureAccess::Bindless && !hasBindlessTextures())
        throw ContextError("bindless textures asked for, but this driver has no GL_ARB_bindless_texture");
    access_ = access;
}

TextureAccess TextureAccessChoice::get() {
    if (!access_) access_ = preferredTextureAccess();
    return *access_;
}

void useTexture(const gl::Program& p, TextureAccess access, const std::string& name, GLuint unit,
                const gl::Texture& texture) {
    if (access == TextureAccess::Units) {
        texture.bind(unit);
        return;
    }
    const GLint location = p.location(name);
    if (location >= 0) glProgramUniformHandleui64ARB(p.id(), location, texture.residentHandle());
}

}  // namespace phasecast::render
