// A GPU timer query (GL_TIME_ELAPSED) around a stretch of GL commands.
#pragma once

#include "render/gl/Object.h"

namespace phasecast::render::gl {

class TimerQuery {
public:
    static TimerQuery create();
    void begin() const { glBeginQuery(GL_TIME_ELAPSED, object_.id()); }
    static void end() { glEndQuery(GL_TIME_ELAPSED); }
    // Waits for the result; milliseconds.
    double milliseconds() const;

private:
    Object<QueryKind> object_;
};

}  // namespace phasecast::render::gl
