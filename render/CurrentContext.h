// What code outside render/ that drives the current context needs of it beyond the passes (the
// render command's timings, the annotation overlay drawn by ImGui's OpenGL backend), so that
// GL calls stay in render/.
#pragma once

namespace phasecast::render {

// Blocks until the GPU has done every command issued so far (glFinish): a timing taken after it
// includes the GPU's work, not only its submission.
void waitForGpu();

// For its life, draws go to `framebuffer`, after a barrier that makes what compute passes wrote
// to the framebuffer's colour texture (as an image) visible to a draw that blends over it; the
// draw framebuffer bound before is bound again at the end.
class DrawTargetScope {
public:
    explicit DrawTargetScope(unsigned framebuffer);
    ~DrawTargetScope();
    DrawTargetScope(const DrawTargetScope&) = delete;
    DrawTargetScope& operator=(const DrawTargetScope&) = delete;

private:
    unsigned previous_ = 0;
};

}  // namespace phasecast::render
