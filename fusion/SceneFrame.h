// What the renderer needs of a scene at one cardiac phase: for every visible modality the
// frame(s) to bind, the blend weight and the world placement. Computed on the CPU from the
// scene; the GPU ray-caster and the CPU reference both consume it.
#pragma once

#include "fusion/PhaseMapping.h"
#include "fusion/Scene.h"

#include <vector>

namespace phasecast::fusion {

struct VolumeAtPhase {
    std::size_t layer = 0;
    FrameBlend frames;           // weight 0 unless the layer interpolates in time
    dmat4 textureFromWorld{1.0};
};

struct PlaneAtPhase {
    std::size_t layer = 0;
    FrameBlend frames;
    dmat4 worldFromTexture{1.0};  // (u, v, 0.5) of the frame -> reference world
};

struct SceneFrame {
    double phase = 0.0;
    std::vector<VolumeAtPhase> volumes;  // visible volumes only, in scene order
    std::vector<PlaneAtPhase> planes;    // visible planes only, in scene order
};

// A visible volume whose frame at a phase is one its read could not give
// (VolumeSequence::missingFrames) is left out: nothing stands in for it.
SceneFrame frameAt(const Scene& scene, double phase);

// The visible volumes whose frame at `phase` is missing, with that frame: what frameAt() left
// out, for the annotations to say and a capture to refuse.
struct MissingFrame {
    std::size_t layer = 0;
    std::size_t frame = 0;
};
std::vector<MissingFrame> missingFramesAt(const Scene& scene, double phase);

}  // namespace phasecast::fusion
