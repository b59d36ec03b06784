// Texture units and limits, from the one file GLSL includes too.
#pragma once

#include "bindings.glsl"
