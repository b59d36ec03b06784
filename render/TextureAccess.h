// How the passes (the march, the reslice) reach their textures: bound to texture units, whose
// number a compute shader may use is the driver's GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS (GL 4.5
// guarantees 16; a scene needing more is refused with the count), or, where the driver has
// GL_ARB_bindless_texture (NVIDIA, AMD; not llvmpipe), as resident 64-bit texture handles
// written into the sampler uniforms: no unit limit, and a phase change writes a handle instead
// of rebinding a unit. The shaders declare their samplers through PC_SAMPLER (bindings.glsl)
// and compile the BINDLESS variant for the second.
#pragma once

#include "render/gl/Program.h"
#include "render/gl/Texture.h"

#include <optional>
#include <string>

namespace phasecast::render {

enum class TextureAccess { Units, Bindless };

// Whether the current context can sample through bindless handles.
bool hasBindlessTextures();
// Bindless where the current context has it, unless the environment sets
// PHASECAST_TEXTURE_UNITS=1 (to measure or test the other way on the same card).
TextureAccess preferredTextureAccess();

// A pass's choice: preferredTextureAccess() on first use unless set; Bindless needs the
// extension (ContextError without it).
class TextureAccessChoice {
public:
    void set(TextureAccess access);
    TextureAccess get();

private:
    std::optional<TextureAccess> access_;
};

// Points the sampler uniform `name` of `p` at `texture`: binds it to `unit`, or writes its
// resident handle.
void useTexture(const gl::Program& p, TextureAccess access, const std::string& name, GLuint unit,
                const gl::Texture& texture);

}  // namespace phasecast::render
