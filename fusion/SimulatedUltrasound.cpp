#include "fusion/SimulatedUltrasound.h"

#include "fusion/DefaultScene.h"
#include "fusion/Speckle.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <tuple>

namespace phasecast::fusion {

TrilinearSampler::TrilinearSampler(const VolumeSequence& sequence)
    : sequence_(sequence), indexFromWorld_(glm::inverse(sequence.geometry.worldFromIndex())) {}

double TrilinearSampler::operator()(std::size_t frame, const dvec3& world, double outside) const {
    const VolumeSequence& seq = sequence_;
    const VolumeGeometry& g = seq.geometry;
    const dvec3 index = transformPoint(indexFromWorld_, world);
    for (int c = 0; c < 3; ++c)
        if (!(index[c] >= -0.5 && index[c] <= g.dims[c] - 0.5)) return outside;
    // Clamp to the outermost voxel centres: inside the outer half voxel the edge value holds.
    const dvec3 p = glm::clamp(index, dvec3(0.0), dvec3(g.dims - 1));
    const ivec3 i0 = glm::min(ivec3(glm::floor(p)), glm::max(g.dims - 2, ivec3(0)));
    const dvec3 t = p - dvec3(i0);
    const auto at = [&](int x, int y, int z) {
        x = std::min(x, g.dims.x - 1);
        y = std::min(y, g.dims.y - 1);
        z = std::min(z, g.dims.z - 1);
        return seq.value(frame, (std::size_t(z) * g.dims.y + y) * g.dims.x + x);
    };
    double v = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
        const double w = (dx ? t.x : 1.0 - t.x) * (dy ? t.y : 1.0 - t.y) * (dz ? t.z : 1.0 - t.z);
        if (w != 0.0) v += w * at(i0.x + dx, i0.y + dy, i0.z + dz);
    }
    return v;
}

VolumeGeometry planeGeometry(const PlanePose& pose, double thicknessMm) {
    VolumeGeometry g;
    g.dims = ivec3(pose.size, 1);
    g.spacing = dvec3(pose.pixelSizeMm, thicknessMm);
    g.origin = pose.origin;
    g.direction = dmat3(pose.uAxis, pose.vAxis, pose.normal());
    return g;
}

std::pair<double, double> simulationWindow(const VolumeSequence& source, const UltrasoundSimulation& sim) {
    if (sim.valueLo < sim.valueHi) return {sim.valueLo, sim.valueHi};
    return valuePercentiles(source, 0.01, 0.995);
}

double echoTruth(const UltrasoundSimulation& sim, double lo, double hi, double value) {
    return std::clamp(sim.echo.brightness((value - lo) / (hi - lo)), 0.0, 1.0);
}

namespace {

// Samples one frame through `value(world)` into 1..255 inside the fan, 0 outside.
FrameData renderFrame(const UltrasoundSimulation& sim, double lo, double hi, std::uint32_t frameSeed,
                      const std::function<double(const dvec3&)>& value) {
    const PlanePose& pose = sim.pose;
    const ivec3 dims(pose.size, 1);
    std::vector<float> speckle;
    if (sim.speckle.enabled)
        speckle = speckleField(dims,
                               ivec3(speckleRadius(sim.speckle.correlationMm, pose.pixelSizeMm.x),
                                     speckleRadius(sim.speckle.correlationMm, pose.pixelSizeMm.y), 0),
                               frameSeed);
    auto data = std::make_shared<std::vector<std::byte>>(std::size_t(pose.size.x) * pose.size.y);
    auto* out = reinterpret_cast<std::uint8_t*>(data->data());
    for (int j = 0; j < pose.size.y; ++j) {
        for (int i = 0; i < pose.size.x; ++i) {
            const std::size_t k = std::size_t(j) * pose.size.x + i;
            if (!sim.sector.contains(pose, i, j)) {
                out[k] = 0;
                continue;
            }
            const double source = value(pose.pixelCentre(i, j));
            if (std::isnan(source)) {  // beyond the source's grid: no tissue, no echo
                out[k] = 0;
                continue;
            }
            double v = echoTruth(sim, lo, hi, source);
            if (!speckle.empty()) v *= speckle[k];
            out[k] = std::uint8_t(1 + std::lround(254.0 * std::clamp(v, 0.0, 1.0)));
        }
    }
    return data;
}

VolumeSequence emptyPlaneSequence(const UltrasoundSimulation& sim) {
    sim.pose.validate();
    VolumeSequence out;
    out.geometry = planeGeometry(sim.pose);
    out.scalarType = ScalarType::UInt8;
    out.components = 1;
    return out;
}

std::uint32_t frameSeed(std::uint32_t seed, std::size_t frame) { return seed * 7919U + std::uint32_t(frame) * 104729U; }

}  // namespace

VolumeSequence simulatePlane(const VolumeSequence& source, const UltrasoundSimulation& sim) {
    if (source.components != 1) throw std::invalid_argument("simulate: the source must have one component");
    if (source.frames.empty()) throw std::invalid_argument("simulate: the source has no frames");
    const std::pair<double, double> window = simulationWindow(source, sim);
    const double lo = window.first, hi = window.second > window.first ? window.second : window.first + 1.0;
    VolumeSequence out = emptyPlaneSequence(sim);
    const TrilinearSampler sample(source);
    for (std::size_t f = 0; f < source.frameCount(); ++f)
        out.frames.push_back(renderFrame(sim, lo, hi, frameSeed(sim.speckle.seed, f),
                                         [&](const dvec3& w) { return sample(f, w, std::nan("")); }));
    out.timing() = source.timing();
    return out;
}

VolumeSequence simulatePlane(const IntensityField& field, const std::vector<double>& phases,
                             const UltrasoundSimulation& sim) {
    if (!(sim.valueLo < sim.valueHi)) throw std::invalid_argument("simulate: a value range lo < hi is needed");
    if (phases.empty()) throw std::invalid_argument("simulate: no phases given");
    VolumeSequence out = emptyPlaneSequence(sim);
    for (std::size_t f = 0; f < phases.size(); ++f)
        out.frames.push_back(renderFrame(sim, sim.valueLo, sim.valueHi, frameSeed(sim.speckle.seed, f),
                                         [&](const dvec3& w) { return field(w, phases[f]); }));
    out.framePhases = phases;
    out.validate();
    return out;
}

double normalizedCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size() || x.empty()) throw std::invalid_argument("correlation: equal, non-empty lists expected");
    const double n = double(x.size());
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    if (sxx == 0.0 || syy == 0.0) return 0.0;
    return sxy / std::sqrt(sxx * syy);
}

}  // namespace phasecast::fusion
