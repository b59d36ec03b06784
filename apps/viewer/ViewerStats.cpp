#include "viewer/ViewerStats.h"

#include "viewer/ViewerState.h"

#include "fusion/Layout.h"

#include <epoxy/gl.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <utility>

#include <malloc.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define PHASECAST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PHASECAST_ASAN 1
#endif
#endif
#ifdef PHASECAST_ASAN
#include <sanitizer/allocator_interface.h>
#endif

namespace phasecast::app {

namespace {

// Counted from the first `stats` on; errors are what the soak test wants, the rest is noise.
unsigned long debugErrors = 0;
void GLAPIENTRY countError(GLenum, GLenum type, GLuint, GLenum, GLsizei, const GLchar*, const void*) {
    if (type == GL_DEBUG_TYPE_ERROR) ++debugErrors;
}

unsigned long glErrorsSoFar() {
    static bool installed = false;
    if (!installed) {
        // Mesa reports through KHR_debug in non-debug contexts too, once enabled; the callback
        // sees every error, where the flags keep one per kind until someone reads them.
        glEnable(GL_DEBUG_OUTPUT);
        glDebugMessageCallback(countError, nullptr);
        installed = true;
    }
    static unsigned long flagged = 0;
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) ++flagged;
    return debugErrors + flagged;
}

std::size_t residentKb() {
    std::ifstream statm("/proc/self/statm");
    std::size_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * std::size_t(::sysconf(_SC_PAGESIZE)) / 1024;
}

std::size_t liveHeapKb() {
#ifdef PHASECAST_ASAN
    return __sanitizer_get_current_allocated_bytes() / 1024;
#else
    const struct mallinfo2 m = ::mallinfo2();
    return (m.uordblks + m.hblkhd) / 1024;
#endif
}

// The reference modality's frame that the renderer binds at the clock's phase (the texture's
// own frame: for a streamed sequence, the resident frame shown in its place).
long shownFrame(const ViewerState& s) {
    const fusion::SceneFrame frame = s.currentFrame();
    if (!s.scene.volumes.empty() && !frame.volumes.empty() && frame.volumes[0].layer == 0)
        return long(s.gpu->volumeFrame(s.scene.volumes[0], frame.volumes[0].frames.a).frame);
    if (s.scene.volumes.empty() && !frame.planes.empty()) return long(frame.planes[0].frames.a);
    return -1;
}

// Frames of the reference volume that have a texture, of all its frames (a streamed sequence:
// those in the ring).
std::pair<std::size_t, std::size_t> residentFrames(const ViewerState& s) {
    if (s.scene.volumes.empty() || !s.scene.volumes[0].sequence) return {0, 0};
    const fusion::VolumeLayer& layer = s.scene.volumes[0];
    const std::size_t total = layer.sequence->frameCount();
    try {
        if (s.gpu->streamed(layer)) return {0, total};
        const render::ResidentSequence& textures = s.gpu->volume(layer);
        std::size_t n = 0;
        for (std::size_t k = 0; k < textures.frameCount(); ++k) n += textures.resident(k) ? 1 : 0;
        return {n, total};
    } catch (const std::out_of_range&) {  // not synced yet
        return {0, total};
    }
}

}  // namespace

std::string viewerStatsLine(ViewerState& s) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    const auto [resident, total] = residentFrames(s);
    char line[640];
    std::snprintf(line, sizeof line,
                  "stats: frames=%d wall_s=%.4f heart_s=%.6f phase=%.6f playing=%d shown=%ld layout=%s gl_errors=%lu "
                  "rss_kb=%zu heap_kb=%zu gpu_bytes=%zu uploads=%zu resident=%zu of=%zu reading=%d progress_drawn=%d",
                  s.framesDrawn, wall, s.clock.cycleTime(), s.clock.phase(), s.clock.playing() ? 1 : 0, shownFrame(s),
                  fusion::layoutName(s.scene.workspace.layout), glErrorsSoFar(), residentKb(), liveHeapKb(),
                  s.gpu->gpuBytes(), s.gpu->uploadCount(), resident, total, s.arriving ? 1 : 0, s.arrivingProgressDrawn);
    return line;
}

}  // namespace phasecast::app
