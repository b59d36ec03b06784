#include "fusion/registration/IntensityRegistration.h"

#include "fusion/registration/MindEvaluator.h"
#include "fusion/registration/MindField.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <stdexcept>

namespace phasecast::fusion {

const char* registrationMetricName(RegistrationMetric metric) {
    switch (metric) {
    case RegistrationMetric::Nmi: return "nmi";
    case RegistrationMetric::Lc2: return "lc2";
    case RegistrationMetric::Mind: return "mind";
    }
    return "nmi";
}

std::optional<RegistrationMetric> registrationMetricFromName(const std::string& name) {
    for (const RegistrationMetric m : {RegistrationMetric::Nmi, RegistrationMetric::Lc2, RegistrationMetric::Mind})
        if (name == registrationMetricName(m)) return m;
    return std::nullopt;
}

bool metricNeedsGradient(RegistrationMetric metric) { return metric == RegistrationMetric::Lc2; }

IntensityRegistrationOptions realUltrasoundOptions(RegistrationMetric metric, double spacingMm, bool volume) {
    IntensityRegistrationOptions o;
    o.metric = metric;
    // Levels of about 2 and 1 mm whatever the ultrasound's own spacing.
    o.levels.clear();
    for (const double mm : {2.0, 1.0}) {
        const int factor = std::max(1, int(std::lround(mm / spacingMm)));
        if (o.levels.empty() || factor < o.levels.back()) o.levels.push_back(factor);
    }
    o.pyramid.gaussian = true;
    o.pyramid.supportErosionMm = 2.0;
    o.coarseStartMm = 6.0;
    o.coarseStartDegrees = 6.0;
    o.evaluationsPerLevel = volume ? 300 : 400;
    return o;
}

namespace {

// Parameters: translation (mm), rotation vector (degrees), and with similarity 100 * ln(scale),
// so that one unit of each moves the sector by roughly one millimetre.
dmat4 poseFromParameters(const std::vector<double>& x, const dvec3& centre, const dmat4& start) {
    const dvec3 t(x[0], x[1], x[2]), r(x[3], x[4], x[5]);
    const double angle = glm::radians(glm::length(r));
    dmat4 rotation(1.0);
    if (angle > 0.0) rotation = glm::mat4_cast(glm::angleAxis(angle, glm::normalize(r)));
    const double scale = x.size() > 6 ? std::exp(x[6] / 100.0) : 1.0;
    return glm::translate(dmat4(1.0), centre + t) * rotation * glm::scale(dmat4(1.0), dvec3(scale)) *
           glm::translate(dmat4(1.0), -centre) * start;
}

dvec3 sectorCentre(const MovingGrid& grid, const dmat4& start) {
    dvec3 sum(0.0);
    double n = 0.0;
    for (std::size_t i = 0; i < grid.points.size(); ++i)
        if (grid.mask[i]) sum += grid.points[i], n += 1.0;
    if (n == 0.0) throw std::invalid_argument("registration: the scan sector of the moving frame is empty");
    return transformPoint(start, sum / n);
}

double overlapFraction(const MetricSamples& s) {
    std::size_t sector = 0, both = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        sector += s.mask[i] != 0;
        both += s.counts(i);
    }
    return sector ? double(both) / double(sector) : 0.0;
}

// The ultrasound's MIND descriptors of a grid (over its mask), computed once per level.
struct UsDescriptors {
    std::vector<float> values;
    int channels = 0;
    std::vector<std::uint8_t> counted;  // the support eroded by the descriptor's reach
};

UsDescriptors usDescriptorsOf(const MovingGrid& grid, RegistrationMetric metric) {
    UsDescriptors d;
    if (metric != RegistrationMetric::Mind) return d;
    d.values = mindSscDescriptors(grid.values, grid.mask, grid.dims, {}, &d.channels);
    d.counted = mindCountedSamples(grid.mask, grid.dims);
    return d;
}

double metricOf(const MetricSamples& s, double gridSpacingMm, const IntensityRegistrationOptions& o,
                std::pair<double, double> mrRange, std::pair<double, double> usRange, double minimumOverlap,
                const UsDescriptors* us = nullptr) {
    if (overlapFraction(s) < minimumOverlap) return 0.0;
    switch (o.metric) {
    case RegistrationMetric::Nmi: {
        NmiOptions n;
        n.bins = o.bins;
        // Fixed ranges: the bins must not move with the pose.
        n.mrRange = {mrRange.first, mrRange.second};
        n.usRange = {usRange.first, usRange.second};
        return normalizedMutualInformation(s, n) - 1.0;
    }
    case RegistrationMetric::Lc2: {
        Lc2Options l;
        l.patchRadius = std::max(1, int(std::lround(0.5 * o.lc2PatchMm / gridSpacingMm)));
        return linearCorrelationOfLinearCombination(s, l);
    }
    case RegistrationMetric::Mind: return us && us->channels > 0 ? mindSscSimilarity(s, us->values, us->channels) : mindSscSimilarity(s, {});
    }
    return 0.0;
}

std::pair<double, double> usRangeOf(const MovingGrid& grid) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < grid.values.size(); ++i)
        if (grid.mask[i]) lo = std::min(lo, grid.values[i]), hi = std::max(hi, grid.values[i]);
    return {lo, hi};
}

// The share of the sector inside the MR at a pose.
double overlapAt(const FixedVolume& fixed, const MovingGrid& grid, const dmat4& pose) {
    MetricSamples s;
    fixed.resample(grid, pose, s);
    return overlapFraction(s);
}

// One level's problem: the grid, the fixed image and what the objective needs.
struct Level {
    const FixedVolume& fixed;
    const MovingGrid& grid;
    const IntensityRegistrationOptions& o;
    std::pair<double, double> usRange;
    double minimumOverlap;
    const dvec3& centre;
    const dmat4& start;
    UsDescriptors us;
    std::unique_ptr<MindField> field;  // MIND on a volume: the MR's descriptors, once per level
    MindEvaluator* device = nullptr;   // set: the level's evaluations go there
    MetricSamples samples;
    int evaluations = 0;
};

double objective(const std::vector<double>& p, std::vector<double>&, void* data) {
    auto& c = *static_cast<Level*>(data);
    ++c.evaluations;
    if (c.device) {
        double overlap = 0.0;
        const double v = c.device->similarity(poseFromParameters(p, c.centre, c.start), &overlap);
        return overlap < c.minimumOverlap ? 0.0 : v;
    }
    if (c.field) {
        double overlap = 0.0;
        const double v = c.field->similarity(c.grid, c.us.values, c.us.channels, c.us.counted, poseFromParameters(p, c.centre, c.start), &overlap);
        return overlap < c.minimumOverlap ? 0.0 : v;
    }
    c.fixed.resample(c.grid, poseFromParameters(p, c.centre, c.start), c.samples);
    return metricOf(c.samples, c.grid.spacingMm, c.o, c.fixed.valueRange(), c.usRange, c.minimumOverlap, &c.us);
}

// BOBYQA from x (in place) within the bounds; returns the best metric found.
double optimise(Level& level, std::vector<double>& x, const std::vector<double>& lower, const std::vector<double>& upper) {
    const unsigned n = unsigned(x.size());
    nlopt::opt opt(nlopt::LN_BOBYQA, n);
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    // The first trust region: a grid step, so that the coarse levels look around widely.
    std::vector<double> step(n, std::max(level.grid.spacingMm, 0.5));
    for (unsigned i = 0; i < n; ++i) {
        const double room = std::min(x[i] - lower[i], upper[i] - x[i]);
        step[i] = std::max(1e-3, std::min(step[i], 0.5 * room));
    }
    opt.set_initial_step(step);
    opt.set_xtol_abs(level.o.toleranceMm);
    opt.set_maxeval(level.o.evaluationsPerLevel);
    opt.set_max_objective(objective, &level);
    double best = 0.0;
    try {
        opt.optimize(x, best);
    } catch (const nlopt::roundoff_limited&) {
        // BOBYQA stopped at the precision of the metric: x holds the best point found.
    }
    return best;
}

// The starts of the coarsest level: the start itself, then +-mm along each axis and
// +-degrees about each.
std::vector<std::vector<double>> coarseStarts(const IntensityRegistrationOptions& o, unsigned n) {
    std::vector<std::vector<double>> starts{std::vector<double>(n, 0.0)};
    for (unsigned i = 0; i < 6; ++i) {
        const double size = i < 3 ? o.coarseStartMm : o.coarseStartDegrees;
        if (!(size > 0.0)) continue;
        for (const double sign : {1.0, -1.0}) {
            std::vector<double> x(n, 0.0);
            x[i] = sign * size;
            starts.push_back(x);
        }
    }
    return starts;
}

}  // namespace

double metricAt(const FixedVolume& fixed, const MovingGrid& grid, const dmat4& referenceFromModality,
                const IntensityRegistrationOptions& options) {
    MetricSamples s;
    fixed.resample(grid, referenceFromModality, s);
    return metricOf(s, grid.spacingMm, options, fixed.valueRange(), usRangeOf(grid), 0.0);
}

PoseDifference poseDifference(const dmat4& a, const dmat4& b, const std::vector<dvec3>& points) {
    PoseDifference d;
    double sum2 = 0.0;
    for (const dvec3& p : points) {
        const dvec3 e = transformPoint(a, p) - transformPoint(b, p);
        sum2 += glm::dot(e, e);
    }
    d.rmsMm = points.empty() ? 0.0 : std::sqrt(sum2 / double(points.size()));
    // The rotation of a * inverse(b), from the trace of its (scale-free) linear part.
    const dmat3 rel = dmat3(a) * glm::inverse(dmat3(b));
    const double s = std::cbrt(std::abs(glm::determinant(rel)));
    const double c = std::clamp(((rel[0][0] + rel[1][1] + rel[2][2]) / s - 1.0) / 2.0, -1.0, 1.0);
    d.degrees = glm::degrees(std::acos(c));
    return d;
}

namespace {

void judge(IntensityRegistrationResult& r, const std::vector<double>& x, const std::vector<double>& upper, double overlapStart,
           const VerdictOptions& v) {
    for (std::size_t i = 0; i < x.size(); ++i) r.verdict.hitBounds |= std::abs(x[i]) >= v.boundShare * upper[i];
    r.verdict.beyondCaptureRange = r.translationMm > v.captureMm || r.rotationDegrees > v.captureDegrees;
    r.verdict.metricTooLow = r.metricAfter < v.minimumMetric;
    r.verdict.lostOverlap = overlapStart > 0.0 && r.overlapAfter / overlapStart < v.minimumOverlap;
}

}  // namespace

IntensityRegistrationResult registerFrame(const FixedVolume& fixed, const MovingFrame& moving, const dmat4& start,
                                          const IntensityRegistrationOptions& o) {
    if (!moving.images) throw std::invalid_argument("registration: no moving images");
    if (o.levels.empty()) throw std::invalid_argument("registration: no resolution levels");
    const auto clock0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    const auto gridAt = [&](int factor) {
        return movingGrid(*moving.images, moving.frame, moving.modalityFromIndex, moving.sector, factor, o.pyramid);
    };
    const MovingGrid finest = gridAt(o.levels.back());
    const dvec3 centre = sectorCentre(finest, start);
    const unsigned n = o.similarity ? 7 : 6;
    std::vector<double> x(n, 0.0), lower(n), upper(n);
    for (unsigned i = 0; i < n; ++i) {
        const double bound = i < 3 ? o.searchMm : i < 6 ? o.searchDegrees : 100.0 * std::log1p(o.maxScaleChange);
        lower[i] = -bound, upper[i] = bound;
    }
    MindEvaluator* const device = o.metric == RegistrationMetric::Mind ? o.evaluator : nullptr;
    // The finest level's metric (no overlap floor), on the device when there is one.
    const auto finestMetric = [&](const dmat4& pose) {
        if (!device) return metricAt(fixed, finest, pose, o);
        const UsDescriptors us = usDescriptorsOf(finest, o.metric);
        device->setLevel(fixed, finest, us.values, us.channels);
        double overlap = 0.0;
        return device->similarity(pose, &overlap);
    };
    IntensityRegistrationResult result;
    result.metricBefore = finestMetric(start);
    const double overlapStart = overlapAt(fixed, finest, start);
    if (!(overlapStart > 0.0)) throw std::invalid_argument("registration: at its start pose the moving frame lies outside the reference MR");
    for (std::size_t l = 0; l < o.levels.size(); ++l) {
        const MovingGrid grid = l + 1 == o.levels.size() ? finest : gridAt(o.levels[l]);
        Level level{fixed, grid, o, usRangeOf(grid), o.minimumOverlap * overlapAt(fixed, grid, start), centre, start,
                    usDescriptorsOf(grid, o.metric), nullptr, device, {}};
        if (device) device->setLevel(fixed, grid, level.us.values, level.us.channels);
        // The descriptor lattice serves the coarsest level's wide search only: interpolated
        // descriptors are smoother off the lattice's nodes, which biases the optimum towards the
        // lattice's own pose by up to half a sample (measured: starts 1-4 mm off did not move).
        // The finer levels recompute the MR's descriptors at every evaluation, without bias.
        if (!device && o.metric == RegistrationMetric::Mind && grid.dims.z > 1 && l == 0 && o.levels.size() > 1)
            level.field = std::make_unique<MindField>(fixed, grid, poseFromParameters(x, centre, start), o.searchMm);
        if (l == 0) {
            // The capture range: the best of several starts at the coarsest level.
            double best = -INFINITY;
            for (std::vector<double> s : coarseStarts(o, n)) {
                const double value = optimise(level, s, lower, upper);
                if (value > best) best = value, x = s;
            }
        } else {
            optimise(level, x, lower, upper);
        }
        result.evaluations += level.evaluations;
    }
    result.referenceFromModality = poseFromParameters(x, centre, start);
    result.metricAfter = finestMetric(result.referenceFromModality);
    if (result.metricAfter < result.metricBefore) {
        // Never hand back a pose worse than the start by the finest level's measure.
        result.referenceFromModality = start;
        result.metricAfter = result.metricBefore;
        std::fill(x.begin(), x.end(), 0.0);
    }
    std::vector<dvec3> centrePoint{transformPoint(glm::inverse(start), centre)};
    const PoseDifference change = poseDifference(result.referenceFromModality, start, centrePoint);
    result.translationMm = change.rmsMm;
    result.rotationDegrees = change.degrees;
    result.scale = std::cbrt(std::abs(glm::determinant(dmat3(result.referenceFromModality) * glm::inverse(dmat3(start)))));
    result.overlapAfter = overlapAt(fixed, finest, result.referenceFromModality);
    judge(result, x, upper, overlapStart, o.verdict);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
    result.cpuSeconds = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    return result;
}

}  // namespace phasecast::fusion
