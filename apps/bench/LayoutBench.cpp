#include "bench/LayoutBench.h"

#include "fusion/Workspace.h"

#include "fusion/SceneFrame.h"
#include "render/FillPass.h"
#include "render/GpuScene.h"
#include "render/LayoutRenderer.h"
#include "render/gl/Framebuffer.h"
#include "render/gl/Query.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <sstream>

namespace phasecast::bench {

using namespace fusion;

namespace {

struct Timing {
    double gpuMs = 0, wallMs = 0;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Median GPU ms (timer queries) and wall ms (up to glFinish) of `draw(frame)` over beating
// frames. llvmpipe has no timer: its GPU figure reads 0 and the wall time is the measure.
Timing medianMs(const Scene& scene, int frames, int warmup, const std::function<void(const SceneFrame&)>& draw) {
    const std::size_t phases = scene.referenceFrameCount();
    const auto& phasesOf = scene.volumes.empty() ? std::vector<double>{0.0} : scene.volumes[0].sequence->framePhases;
    std::vector<render::gl::TimerQuery> queries;
    for (int i = 0; i < frames; ++i) queries.push_back(render::gl::TimerQuery::create());
    std::vector<double> wall;
    for (int i = -warmup; i < frames; ++i) {
        const SceneFrame frame = frameAt(scene, phasesOf[std::size_t(i + warmup) % phases]);
        const auto start = std::chrono::steady_clock::now();
        if (i >= 0) queries[std::size_t(i)].begin();
        draw(frame);
        if (i >= 0) render::gl::TimerQuery::end();
        glFinish();
        if (i >= 0) wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::vector<double> gpu;
    for (auto& q : queries) gpu.push_back(q.milliseconds());
    return {median(gpu), median(wall)};
}

}  // namespace

LayoutCost runLayoutBenchmark(const Scene& sceneIn, LayoutKind layout, ivec2 size, int frames, int warmup) {
    LayoutCost cost;
    cost.layout = layoutName(layout);
    cost.size = size;
    cost.frames = frames;
    Scene alone = sceneIn;
    alone.workspace.layout = LayoutKind::Single;
    alone.workspace.views.clear();
    Scene laidOut = sceneIn;
    laidOut.workspace.layout = layout;
    laidOut.workspace.views.clear();
    render::GpuScene gpu;
    gpu.sync(sceneIn);
    render::gl::Framebuffer target(size.x, size.y);
    render::LayoutRenderer renderer;
    ViewState axial;
    axial.spec.kind = ViewKind::Axial;
    const Timing threeD = medianMs(alone, frames, warmup, [&](const SceneFrame& f) { renderer.render(alone, f, gpu, target); });
    const Timing all = medianMs(laidOut, frames, warmup, [&](const SceneFrame& f) { renderer.render(laidOut, f, gpu, target); });
    const Timing slice = medianMs(alone, frames, warmup,
                                  [&](const SceneFrame& f) { renderer.renderView(alone, f, gpu, axial, target, {{0, 0}, size}); });
    const std::vector<ViewState> views = slotViews(laidOut.workspace, laidOut.planes.size());
    const std::vector<render::ViewRect> rects = render::layoutViewRects(layout, size);
    for (std::size_t i = 0; i < rects.size() && i < views.size(); ++i) {
        const Timing part = medianMs(laidOut, frames, warmup, [&](const SceneFrame& f) {
            renderer.renderView(laidOut, f, gpu, views[i], target, rects[i]);
        });
        cost.parts.push_back({views[i].spec.name(), rects[i].size, part.gpuMs, part.wallMs});
    }
    render::FillPass fill;
    std::vector<render::ViewRect> gaps;
    for (const PixelRect& g : uncoveredRects(layoutRects(layout, size), size)) gaps.push_back({g.origin, g.size});
    const Timing gapFill = medianMs(laidOut, frames, warmup, [&](const SceneFrame&) { fill.fill(gaps, render::LayoutRenderer::GapColour, target); });
    const Timing clear = medianMs(laidOut, frames, warmup, [&](const SceneFrame&) {
        glClearTexSubImage(target.colour().id(), 0, 0, 0, 0, size.x, size.y, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                           render::LayoutRenderer::GapColour.data());
    });
    cost.gapsGpuMs = gapFill.gpuMs, cost.gapsWallMs = gapFill.wallMs;
    cost.fullClearGpuMs = clear.gpuMs, cost.fullClearWallMs = clear.wallMs;
    cost.threeDGpuMs = threeD.gpuMs, cost.layoutGpuMs = all.gpuMs, cost.sliceGpuMs = slice.gpuMs;
    cost.threeDWallMs = threeD.wallMs, cost.layoutWallMs = all.wallMs, cost.sliceWallMs = slice.wallMs;
    return cost;
}

nlohmann::json LayoutCost::toJson() const {
    return {{"layout", layout},
            {"size", {size.x, size.y}},
            {"frames", frames},
            {"mode", "beating"},
            {"threeDGpuMs", threeDGpuMs},
            {"layoutGpuMs", layoutGpuMs},
            {"sliceGpuMs", sliceGpuMs},
            {"threeDWallMs", threeDWallMs},
            {"layoutWallMs", layoutWallMs},
            {"sliceWallMs", sliceWallMs},
            {"layoutOverThreeD", layoutRatio()},
            {"sliceOverThreeD", sliceRatio()},
            {"ratiosFrom", gpuTimed() ? "gpu" : "wall"},
            {"gapsGpuMs", gapsGpuMs},
            {"gapsWallMs", gapsWallMs},
            {"fullClearGpuMs", fullClearGpuMs},
            {"fullClearWallMs", fullClearWallMs},
            {"views", [&] {
                 nlohmann::json views = nlohmann::json::array();
                 for (const ViewPart& v : parts)
                     views.push_back({{"view", v.view}, {"size", {v.size.x, v.size.y}}, {"gpuMs", v.gpuMs}, {"wallMs", v.wallMs}});
                 return views;
             }()}};
}

std::string LayoutCost::table() const {
    char text[600];
    std::snprintf(text, sizeof text,
                  "layout %s at %dx%d, beating, median over %d frames (ratios from %s)\n"
                  "                     GPU ms   wall ms\n"
                  "  3d view alone     %8.3f  %8.3f\n  layout %-10s %8.3f  %8.3f  (%.3f x the 3d view; target 2x2 <= 1.3)\n"
                  "  one slice (axial) %8.3f  %8.3f  (%.1f %% of the 3d view; target <= 5 %%)\n",
                  layout.c_str(), size.x, size.y, frames, gpuTimed() ? "GPU time" : "wall time (no GPU timer)",
                  threeDGpuMs, threeDWallMs, layout.c_str(), layoutGpuMs, layoutWallMs, layoutRatio(), sliceGpuMs, sliceWallMs,
                  100.0 * sliceRatio());
    std::string table = text;
    double sumGpu = 0, sumWall = 0;
    for (const ViewPart& v : parts) {
        std::snprintf(text, sizeof text, "  view %-12s %8.3f  %8.3f  (alone in its %dx%d rectangle)\n", v.view.c_str(), v.gpuMs,
                      v.wallMs, v.size.x, v.size.y);
        table += text;
        sumGpu += v.gpuMs, sumWall += v.wallMs;
    }
    if (!parts.empty()) {
        std::snprintf(text, sizeof text, "  sum of the views  %8.3f  %8.3f  (the layout less this: gaps' fill, cursor marker)\n",
                      sumGpu, sumWall);
        table += text;
        std::snprintf(text, sizeof text,
                      "  gaps' fill        %8.3f  %8.3f  (compute passes over the gaps alone)\n"
                      "  full clear        %8.3f  %8.3f  (glClearTexSubImage of the whole target alone: the layout before 2026-12-21)\n",
                      gapsGpuMs, gapsWallMs, fullClearGpuMs, fullClearWallMs);
        table += text;
    }
    return table;
}

}  // namespace phasecast::bench
