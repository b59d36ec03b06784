// Counters for long scripted runs (the script's `stats` command; tests/viewer/ViewerSoakTest.cpp
// reads them): GL errors since the first call, host memory, the GPU scene's memory accounting,
// and the clock with the frame it selects. One line per call, `key=value` words.
#pragma once

#include <string>

namespace phasecast::app {

struct ViewerState;

// "stats: frames=N wall_s=T heart_s=H phase=P playing=0|1 shown=K layout=L gl_errors=E
//  rss_kb=R heap_kb=B gpu_bytes=G uploads=U"
// gl_errors counts every GL error since the first call (a KHR_debug callback, plus the error
// flags drained at each call); heap_kb is the live heap (the sanitizer allocator's count in an
// ASan build, whose quarantine of freed blocks makes the resident size meaningless).
std::string viewerStatsLine(ViewerState& s);

}  // namespace phasecast::app
