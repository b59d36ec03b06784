// What a layout costs against the 3D view alone (`bench --layout L`): median GPU and wall time per
// beating frame (the phase changes every frame, by rebinding resident textures) of the 3D view
// alone, of layout L, and of one slice view (axial) alone, all at the same picture size; and
// each view of layout L drawn alone into its own rectangle, so that the sum of the views can be
// held against the whole layout (what is left is the gaps' fill and the cursor's marker). Also
// timed alone: the gaps' fill (render::FillPass), and a clear of the whole target through
// glClearTexSubImage, what the layout did before 2026-12-21 (docs/PERFORMANCE.md).
// The targets (issue 8): 2x2 <= 1.3 x the 3D view at 1920x1080; a slice view <= 5 % of it.
#pragma once

#include "fusion/Scene.h"

#include <nlohmann/json.hpp>

#include <string>

namespace phasecast::bench {

struct LayoutCost {
    struct ViewPart {
        std::string view;  // ViewSpec::name(): 3d, axial, ...
        ivec2 size{0, 0};
        double gpuMs = 0, wallMs = 0;
    };
    std::string layout;
    ivec2 size{0, 0};
    int frames = 0;
    double threeDGpuMs = 0, layoutGpuMs = 0, sliceGpuMs = 0;
    double threeDWallMs = 0, layoutWallMs = 0, sliceWallMs = 0;  // up to glFinish, per frame
    std::vector<ViewPart> parts;  // the layout's views, each alone in its rectangle
    double gapsGpuMs = 0, gapsWallMs = 0;            // the gaps' fill passes alone
    double fullClearGpuMs = 0, fullClearWallMs = 0;  // glClearTexSubImage of the whole target alone
    // Ratios from GPU time where the driver times (a 3D view takes more than a microsecond),
    // else from wall time (llvmpipe's timer reads about 0).
    bool gpuTimed() const { return threeDGpuMs > 1e-3; }
    double layoutRatio() const {
        return gpuTimed() ? layoutGpuMs / threeDGpuMs : threeDWallMs > 0 ? layoutWallMs / threeDWallMs : 0.0;
    }
    double sliceRatio() const {
        return gpuTimed() ? sliceGpuMs / threeDGpuMs : threeDWallMs > 0 ? sliceWallMs / threeDWallMs : 0.0;
    }
    nlohmann::json toJson() const;
    std::string table() const;
};

// Needs a current GL 4.5 context.
LayoutCost runLayoutBenchmark(const fusion::Scene& scene, fusion::LayoutKind layout, ivec2 size, int frames, int warmup = 10);

}  // namespace phasecast::bench
