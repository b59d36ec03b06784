#include "render/gl/Query.h"

namespace phasecast::render::gl {

TimerQuery TimerQuery::create() {
    TimerQuery q;
    GLuint id = 0;
    glCreateQueries(GL_TIME_ELAPSED, 1, &id);
    q.object_ = Object<QueryKind>::wrap(id);
    return q;
}

double TimerQuery::milliseconds() const {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(object_.id(), GL_QUERY_RESULT, &ns);
    return double(ns) * 1e-6;
}

}  // namespace phasecast::render::gl
