#include "bench/RegistrationBench.h"

#include "fusion/registration/MindEvaluator.h"
#include "fusion/registration/RealPairTrials.h"
#include "fusion/registration/SimulatedTrials.h"
#include "io/VolumeFileReader.h"
#include "render/GlContext.h"
#include "render/RegistrationMetricPass.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace phasecast::bench {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// One level's metric: the GPU's and the CPU reference's value at the tracked pose, the upload
// time, and the median wall time of one GPU evaluation at poses about it.
nlohmann::ordered_json timeLevel(const fusion::FixedVolume& fixed, const fusion::MovingFrame& volume, int factor,
                                 const fusion::PyramidOptions& pyramid, const RegistrationBenchOptions& o, render::RegistrationMetricPass& pass) {
    const fusion::MovingGrid grid = fusion::movingGrid(*volume.images, volume.frame, volume.modalityFromIndex, volume.sector, factor, pyramid);
    int channels = 0;
    const std::vector<float> us = fusion::mindSscDescriptors(grid.values, grid.mask, grid.dims, {}, &channels);
    auto t0 = Clock::now();
    pass.setLevel(fixed, grid, us, channels);
    double overlap = 0.0;
    const double gpu = pass.similarity(dmat4(1.0), &overlap);
    const double firstMs = msSince(t0);
    t0 = Clock::now();
    fusion::MetricSamples s;
    fixed.resample(grid, dmat4(1.0), s);
    const double cpu = fusion::mindSscSimilarity(s, us, channels);
    const double cpuMs = msSince(t0);
    std::vector<double> ms;
    for (int k = 0; k < o.evaluations; ++k) {
        const dmat4 pose = glm::translate(dmat4(1.0), dvec3(0.01 * k, -0.007 * k, 0.005 * k));
        t0 = Clock::now();
        pass.similarity(pose, &overlap);
        ms.push_back(msSince(t0));
    }
    std::printf("  level %2d: %3dx%3dx%3d samples, GPU %.6f CPU %.6f (diff %.1e); upload + first %.1f ms, GPU %.3f ms an evaluation "
                "(median of %d), CPU %.1f ms\n",
                factor, grid.dims.x, grid.dims.y, grid.dims.z, gpu, cpu, gpu - cpu, firstMs, median(ms), o.evaluations, cpuMs);
    return {{"factor", factor}, {"dims", {grid.dims.x, grid.dims.y, grid.dims.z}}, {"gpuMetric", gpu}, {"cpuMetric", cpu},
            {"uploadAndFirstMs", firstMs}, {"medianEvaluationMs", median(ms)}, {"cpuEvaluationMs", cpuMs}};
}

// The 3D pair from the tracked pose, every evaluation on the GPU.
nlohmann::ordered_json timeVolume(const fusion::FixedVolume& fixed, const fusion::MovingFrame& volume,
                                  const fusion::IntensityRegistrationOptions& options) {
    const std::vector<dvec3> support = fusion::supportPoints(volume, 2);
    const fusion::IntensityRegistrationResult r = fusion::registerFrame(fixed, volume, dmat4(1.0), options);
    const double rms = fusion::poseDifference(r.referenceFromModality, dmat4(1.0), support).rmsMm;
    std::printf("  3D pair from the tracked pose: %.3f s wall (%.2f s CPU), %d evaluations, %.3f mm RMS from it, metric %.4f -> %.4f\n",
                r.seconds, r.cpuSeconds, r.evaluations, rms, r.metricBefore, r.metricAfter);
    return {{"wallSeconds", r.seconds}, {"cpuSeconds", r.cpuSeconds}, {"evaluations", r.evaluations}, {"rmsFromTrackedMm", rms},
            {"metricBefore", r.metricBefore}, {"metricAfter", r.metricAfter}};
}

// Planes from a warm start: what live tracking does frame after frame (no multi-start).
nlohmann::ordered_json timePlanes(const fusion::VolumeSequence& us, const fusion::FixedVolume& fixed, const RegistrationBenchOptions& o,
                                  render::RegistrationMetricPass& pass) {
    fusion::IntensityRegistrationOptions warm = fusion::realUltrasoundOptions(fusion::RegistrationMetric::Mind, 0.5, false);
    warm.coarseStartMm = warm.coarseStartDegrees = 0.0;
    warm.evaluator = &pass;
    fusion::TrialOptions offset;
    offset.minMm = offset.maxMm = o.warmMm;
    offset.minDegrees = offset.maxDegrees = o.warmDegrees;
    std::vector<double> ms, errors;
    int evaluations = 0;
    for (int k = 0; k < o.planes; ++k) {
        fusion::ReslicedPlane plane;
        fusion::reslicePlane(us, 1000u + std::uint32_t(k), 60.0, 0.5, 0.4, plane);
        const std::vector<dvec3> points = fusion::supportPoints(plane.frame, 1);
        const dmat4 start = fusion::randomRigidOffset(2000u + std::uint32_t(k), fusion::centroid(points), offset);
        const fusion::IntensityRegistrationResult p = fusion::registerFrame(fixed, plane.frame, start, warm);
        ms.push_back(1000.0 * p.seconds);
        errors.push_back(fusion::poseDifference(p.referenceFromModality, dmat4(1.0), points).rmsMm);
        evaluations += p.evaluations;
    }
    const int each = o.planes ? evaluations / o.planes : 0;
    std::printf("  %d planes 60 mm at 0.5 mm from %.1f mm / %.1f deg: median %.2f ms wall each (%d evaluations each on average), "
                "median error %.3f mm\n",
                o.planes, o.warmMm, o.warmDegrees, median(ms), each, median(errors));
    return {{"count", o.planes}, {"medianWallMs", median(ms)}, {"medianErrorMm", median(errors)}, {"evaluationsEach", each}};
}

}  // namespace

nlohmann::ordered_json runRegistrationBench(const std::filesystem::path& mrFile, const std::filesystem::path& usFile,
                                            const RegistrationBenchOptions& o) {
    const fusion::VolumeSequence mr = io::readVolumeFile(mrFile);
    const fusion::VolumeSequence us = io::readVolumeFile(usFile);
    const double spacing = std::min({us.geometry.spacing.x, us.geometry.spacing.y, us.geometry.spacing.z});
    fusion::IntensityRegistrationOptions options = fusion::realUltrasoundOptions(fusion::RegistrationMetric::Mind, spacing, true);
    const fusion::FixedVolume fixed(mr, 0, false);
    const fusion::MovingFrame volume = fusion::ultrasoundVolumeFrame(us);
    render::RegistrationMetricPass pass;
    options.evaluator = &pass;
    nlohmann::ordered_json out{{"renderer", render::glRendererString()}, {"levels", nlohmann::json::array()}};
    const ivec3 d = us.geometry.dims;
    std::printf("registration metric (MIND-SSC) on the GPU, %s (%dx%dx%d) against %s\n", usFile.filename().c_str(), d.x, d.y, d.z,
                mrFile.filename().c_str());
    for (const int factor : options.levels) out["levels"].push_back(timeLevel(fixed, volume, factor, options.pyramid, o, pass));
    out["volume"] = o.volume ? timeVolume(fixed, volume, options) : nlohmann::ordered_json();
    out["planes"] = timePlanes(us, fixed, o, pass);
    return out;
}

}  // namespace phasecast::bench
