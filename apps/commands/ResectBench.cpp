// phasecast register-bench --resect DIR: registration on the one real MR-US pair (RESECT case
// 24, MR and 3D ultrasound on one grid, aligned by tracking), measured as issue 20 states:
// (a) from the tracked pose, the result's RMS displacement over the ultrasound's non-zero voxels;
// (b) N seeded starts uniform in 0-10 mm / 0-10 degrees about the volume's centre: the share that
//     ends within 1 mm RMS of (a)'s result;
// (c) planes resliced from the ultrasound at random poses, registered back to the MR from
//     5 mm / 5 degrees off: the share within 1 mm RMS (over the plane's support) of the truth.
// Seconds per registration are the processor time of its one thread (std::clock); the wall time
// of a shared machine says little. docs/PERFORMANCE.md holds the output.
#include "Commands.h"
#include "Options.h"

#include "fusion/registration/MindEvaluator.h"
#include "fusion/registration/RealPairTrials.h"
#include "fusion/registration/SimulatedTrials.h"
#include "io/InputError.h"
#include "io/VolumeReader.h"
#include "io/output/OutputFile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace phasecast::app {

namespace {

struct Tally {
    int done = 0, within = 0;
    double seconds = 0.0, worstMm = 0.0;
    std::vector<double> errors;
    void add(double errorMm, double s, double tolerance) {
        ++done;
        within += errorMm <= tolerance;
        seconds += s;
        worstMm = std::max(worstMm, errorMm);
        errors.push_back(errorMm);
    }
    double median() const {
        std::vector<double> e = errors;
        std::sort(e.begin(), e.end());
        return e.empty() ? 0.0 : e[e.size() / 2];
    }
    nlohmann::ordered_json json() const {
        return {{"runs", done}, {"within1mm", done ? double(within) / done : 0.0}, {"medianMm", median()},
                {"worstMm", worstMm}, {"secondsEach", done ? seconds / done : 0.0}};
    }
};

std::vector<int> parseLevels(const std::string& text, const char* option) {
    std::vector<int> levels;
    for (std::size_t at = 0; at <= text.size();) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const int f = std::atoi(text.substr(at, comma - at).c_str());
        if (f < 1 || f > 64) throw UsageError(std::string(option) + ": expected factors 1-64 such as 4,2");
        levels.push_back(f);
        at = comma + 1;
    }
    return levels;
}

fusion::IntensityRegistrationOptions optionsFor(const RegisterBenchArgs& args, double spacingMm, bool volume) {
    // mind-direct: MIND with the MR's descriptors recomputed at every evaluation of every level
    // (fusion::CpuMindEvaluator; what --gpu does), not the coarsest level's descriptor lattice.
    const auto metric = fusion::registrationMetricFromName(args.metric == "mind-direct" ? "mind" : args.metric);
    if (!metric) throw UsageError("--metric: expected nmi, lc2, mind or mind-direct");
    fusion::IntensityRegistrationOptions o = fusion::realUltrasoundOptions(*metric, spacingMm, volume);
    if (args.levelsGiven) o.levels = parseLevels(args.levels, "--levels");
    if (!volume && !args.planeLevels.empty()) o.levels = parseLevels(args.planeLevels, "--plane-levels");
    o.lc2PatchMm = args.patchMm;
    if (args.coarseStarts >= 0) o.coarseStartMm = o.coarseStartDegrees = args.coarseStarts;
    return o;
}

// With --verbose: the plane's metric at its finest level about its true pose, shifted along its
// normal and along its rows: where the metric's optimum lies relative to the truth.
void profilePlane(const fusion::FixedVolume& fixed, const fusion::MovingFrame& frame, const fusion::IntensityRegistrationOptions& o) {
    const fusion::MovingGrid grid = fusion::movingGrid(*frame.images, frame.frame, frame.modalityFromIndex, frame.sector, o.levels.back(), o.pyramid);
    const dvec3 u = glm::normalize(dvec3(frame.modalityFromIndex[0])), v = glm::normalize(dvec3(frame.modalityFromIndex[1]));
    const std::pair<const char*, dvec3> axes[] = {{"normal", glm::normalize(glm::cross(u, v))}, {"rows", u}};
    for (const auto& [name, axis] : axes) {
        std::printf("      metric along the %-6s", name);
        for (const double mm : {-4.0, -2.0, -1.0, 0.0, 1.0, 2.0, 4.0})
            std::printf(" %+.0f:%.4f", mm, fusion::metricAt(fixed, grid, glm::translate(dmat4(1.0), axis * mm), o));
        std::printf("\n");
    }
}

void line(const char* what, const Tally& t) {
    std::printf("%-34s %4d runs  %5.1f%% within 1 mm  median %6.3f mm  worst %7.3f mm  %6.2f s CPU each\n", what, t.done,
                t.done ? 100.0 * t.within / t.done : 0.0, t.median(), t.worstMm, t.done ? t.seconds / t.done : 0.0);
}

// (c): planes resliced from the ultrasound at random poses, registered back from 5 mm / 5 degrees.
Tally measurePlanes(const RegisterBenchArgs& args, const fusion::VolumeSequence& us, const fusion::FixedVolume& fixed,
                    fusion::MindEvaluator* evaluator) {
    fusion::IntensityRegistrationOptions planeOptions = optionsFor(args, args.planePixelMm, false);
    planeOptions.evaluator = evaluator;
    fusion::TrialOptions planeOffset;
    planeOffset.minMm = planeOffset.maxMm = 5.0;
    planeOffset.minDegrees = planeOffset.maxDegrees = 5.0;
    Tally planes;
    for (int k = 0; k < args.planes; ++k) {
        fusion::ReslicedPlane plane;
        fusion::reslicePlane(us, args.seed + 1000u + std::uint32_t(k), args.planeSizeMm, args.planePixelMm, 0.4, plane);
        const std::vector<dvec3> points = fusion::supportPoints(plane.frame, 1);
        const dmat4 start = fusion::randomRigidOffset(args.seed + 2000u + std::uint32_t(k), fusion::centroid(points), planeOffset);
        const fusion::IntensityRegistrationResult r = registerFrame(fixed, plane.frame, start, planeOptions);
        const double e = fusion::poseDifference(r.referenceFromModality, dmat4(1.0), points).rmsMm;
        planes.add(e, r.cpuSeconds, 1.0);
        if (args.verbose)
            std::printf("    plane %2d (%3.0f%% support): %6.2f mm off -> %6.3f mm, %5.3f s %s\n", k, 100.0 * plane.supportShare,
                        fusion::poseDifference(start, dmat4(1.0), points).rmsMm, e, r.cpuSeconds,
                        r.verdict.summary(r.translationMm, r.rotationDegrees, planeOptions.verdict).c_str());
        if (args.verbose) profilePlane(fixed, plane.frame, planeOptions);
    }
    return planes;
}

}  // namespace

int runResectBench(const RegisterBenchArgs& args) {
    const std::filesystem::path mrPath = args.resect / "Case24-T1.nii.gz", usPath = args.resect / "Case24-US.nii.gz";
    const fusion::VolumeSequence mr = io::readVolumeSequence(mrPath);
    const fusion::VolumeSequence us = io::readVolumeSequence(usPath);
    const double spacing = std::min({us.geometry.spacing.x, us.geometry.spacing.y, us.geometry.spacing.z});
    fusion::CpuMindEvaluator direct;
    fusion::IntensityRegistrationOptions o = optionsFor(args, spacing, true);
    if (args.metric == "mind-direct") o.evaluator = &direct;
    const fusion::FixedVolume fixed(mr, 0, fusion::metricNeedsGradient(o.metric));
    const fusion::MovingFrame volume = fusion::ultrasoundVolumeFrame(us);
    const std::vector<dvec3> support = fusion::supportPoints(volume, 1);
    const auto [lo, hi] = us.geometry.worldBounds();
    const dvec3 volumeCentre = 0.5 * (lo + hi);
    std::printf("RESECT case 24, metric %s, levels", fusion::registrationMetricName(o.metric));
    for (int f : o.levels) std::printf(" %d", f);
    std::size_t mrZero = 0;
    for (std::size_t i = 0; i < volume.sector.size(); ++i) mrZero += volume.sector[i] && mr.value(0, i) == 0.0;
    std::printf(", %zu support voxels (MR zero on %.1f %% of them)\n", support.size(), 100.0 * double(mrZero) / double(support.size()));

    // (a) From the tracked pose (the identity).
    fusion::IntensityRegistrationResult tracked;
    if (!args.planesOnly) tracked = registerFrame(fixed, volume, dmat4(1.0), o);
    const double trackedMm = fusion::poseDifference(tracked.referenceFromModality, dmat4(1.0), support).rmsMm;
    if (!args.planesOnly)
        std::printf("(a) from the tracked pose: %.3f mm RMS from it (%.3f deg), metric %.4f -> %.4f, %.2f s (%.2f s CPU), %s\n", trackedMm,
                    tracked.rotationDegrees, tracked.metricBefore, tracked.metricAfter, tracked.seconds, tracked.cpuSeconds,
                    tracked.verdict.summary(tracked.translationMm, tracked.rotationDegrees, o.verdict).c_str());

    // (b) Seeded starts about the volume's centre.
    fusion::TrialOptions offsets;
    offsets.maxMm = args.maxMm;
    offsets.maxDegrees = args.maxDegrees;
    Tally starts, startsToTracked;
    int poorFlagged = 0, poorAndFar = 0;
    for (int k = 0; k < (args.planesOnly ? 0 : args.starts); ++k) {
        const dmat4 start = fusion::randomRigidOffset(args.seed + std::uint32_t(k), volumeCentre, offsets);
        const fusion::IntensityRegistrationResult r = registerFrame(fixed, volume, start, o);
        const double e = fusion::poseDifference(r.referenceFromModality, tracked.referenceFromModality, support).rmsMm;
        starts.add(e, r.cpuSeconds, 1.0);
        startsToTracked.add(fusion::poseDifference(r.referenceFromModality, dmat4(1.0), support).rmsMm, r.cpuSeconds, 1.0);
        poorFlagged += r.verdict.poor();
        poorAndFar += r.verdict.poor() && e > 1.0;
        if (args.verbose)
            std::printf("    start %2d: %6.2f mm RMS off -> %6.3f mm from (a), %6.3f from tracked, %5.2f s %s\n", k,
                        fusion::poseDifference(start, dmat4(1.0), support).rmsMm, e,
                        fusion::poseDifference(r.referenceFromModality, dmat4(1.0), support).rmsMm, r.cpuSeconds,
                        r.verdict.summary(r.translationMm, r.rotationDegrees, o.verdict).c_str());
    }
    line("(b) starts 0-10 mm/deg, to (a)", starts);
    line("    the same, to the tracked pose", startsToTracked);
    std::printf("    verdict poor: %d (of which %d really missed)\n", poorFlagged, poorAndFar);

    // (c) Planes resliced from the ultrasound, registered from 5 mm / 5 degrees.
    const Tally planes = measurePlanes(args, us, fixed, o.evaluator);
    line("(c) resliced planes from 5 mm/5 deg", planes);

    if (!args.json.empty()) {
        nlohmann::ordered_json out{{"pair", "RESECT case 24"},
                                   {"metric", fusion::registrationMetricName(o.metric)},
                                   {"levels", o.levels},
                                   {"fromTracked", {{"rmsMm", trackedMm}, {"degrees", tracked.rotationDegrees},
                                                    {"metricBefore", tracked.metricBefore}, {"metricAfter", tracked.metricAfter},
                                                    {"seconds", tracked.seconds}, {"cpuSeconds", tracked.cpuSeconds}}},
                                   {"starts", starts.json()},
                                   {"startsToTracked", startsToTracked.json()},
                                   {"planes", planes.json()}};
        io::writeOutputFile(args.json, io::Overwrite::Yes, out.dump(2) + "\n");
    }
    return 0;
}

}  // namespace phasecast::app
