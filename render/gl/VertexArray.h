// An empty vertex array: the ray-cast pass draws one full-screen triangle from gl_VertexID.
#pragma once

#include "render/gl/Object.h"

namespace phasecast::render::gl {

class VertexArray {
public:
    static VertexArray create() {
        VertexArray v;
        GLuint id = 0;
        glCreateVertexArrays(1, &id);
        v.object_ = Object<VertexArrayKind>::wrap(id);
        return v;
    }
    void bind() const { glBindVertexArray(object_.id()); }

private:
    Object<VertexArrayKind> object_;
};

}  // namespace phasecast::render::gl
