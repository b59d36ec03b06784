#include "fusion/Phantom.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace phasecast::fusion {

namespace {

constexpr double Pi = 3.14159265358979323846;

// Smooth inside-ness of an ellipsoid: 1 inside, 0 outside, over about `edgeMm` of blur.
double ellipsoid(const dvec3& p, const dvec3& centre, const dmat3& axes, const dvec3& radii, double edgeMm) {
    const dvec3 local = glm::transpose(axes) * (p - centre);
    const double r = glm::length(local / radii);
    const double meanRadius = (radii.x + radii.y + radii.z) / 3.0;
    const double signedMm = (r - 1.0) * meanRadius;
    return std::clamp(0.5 - signedMm / edgeMm, 0.0, 1.0);
}

// The long axis of the heart points from base to apex: left, anterior and inferior.
dmat3 heartAxes() {
    const dmat4 rz = glm::rotate(dmat4(1.0), glm::radians(35.0), dvec3(0, 0, 1));
    const dmat4 rx = glm::rotate(dmat4(1.0), glm::radians(-25.0), dvec3(1, 0, 0));
    return dmat3(rz * rx);
}

std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16; x *= 0x7feb352dU;
    x ^= x >> 15; x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

}  // namespace

double phantomContraction(double phi) {
    phi -= std::floor(phi);
    const double relaxEnd = 2.0 * PhantomEndSystole;
    if (phi >= relaxEnd) return 0.0;
    const double s = std::sin(Pi * phi / relaxEnd);
    return s * s;
}

double phantomIntensity(const dvec3& p, double phi) {
    const double c = phantomContraction(phi);
    static const dmat3 axes = heartAxes();
    const dvec3 lvCentre(8.0, 0.0, 0.0);
    const dvec3 rvCentre(-18.0, -6.0, 4.0);
    // Wall thickens in systole while the cavity shrinks: the myocardial volume stays similar.
    const dvec3 lvOuter = dvec3(30.0, 30.0, 46.0) * (1.0 - 0.10 * c);
    const dvec3 lvInner = dvec3(20.0, 20.0, 36.0) * (1.0 - 0.32 * c);
    const dvec3 rvOuter = dvec3(28.0, 18.0, 38.0) * (1.0 - 0.12 * c);
    const dvec3 rvInner = dvec3(24.0, 14.0, 34.0) * (1.0 - 0.30 * c);
    const double edge = 2.0;

    const double torso = ellipsoid(p, dvec3(0.0, 5.0, 0.0), dmat3(1.0), dvec3(75.0, 60.0, 200.0), 3.0);
    const double lvWall = ellipsoid(p, lvCentre, axes, lvOuter, edge);
    const double lvBlood = ellipsoid(p, lvCentre, axes, lvInner, edge);
    const double rvWall = ellipsoid(p, rvCentre, axes, rvOuter, edge) * (1.0 - lvWall);
    const double rvBlood = ellipsoid(p, rvCentre, axes, rvInner, edge) * (1.0 - lvWall);

    double v = 0.12 * torso;
    v = glm::mix(v, 0.45, std::max(lvWall, rvWall));   // myocardium
    v = glm::mix(v, 0.95, std::max(lvBlood, rvBlood)); // blood pools
    return v;
}

VolumeSequence makeHeartPhantom(const PhantomOptions& o, const std::function<void(int, int)>& progress) {
    if (o.size < 4 || o.size > 1024) throw std::invalid_argument("size: expected 4 to 1024 voxels");
    if (o.phases < 1 || o.phases > 256) throw std::invalid_argument("phases: expected 1 to 256");
    VolumeSequence seq;
    seq.geometry.dims = ivec3(o.size);
    const double spacing = o.fieldOfViewMm / o.size;
    seq.geometry.spacing = dvec3(spacing);
    seq.geometry.origin = dvec3(-0.5 * o.fieldOfViewMm + 0.5 * spacing);
    seq.scalarType = ScalarType::UInt16;
    seq.components = 1;
    seq.frameTimeMs = 1000.0 / o.phases;  // one cycle per second at 60 bpm

    const std::size_t n = seq.geometry.voxelCount();
    const dmat4 worldFromIndex = seq.geometry.worldFromIndex();
    const unsigned threads = std::max(1u, std::min(16u, std::thread::hardware_concurrency()));
    for (int f = 0; f < o.phases; ++f) {
        auto data = std::make_shared<std::vector<std::byte>>(n * 2);
        auto* out = reinterpret_cast<std::uint16_t*>(data->data());
        const double phi = double(f) / o.phases;
        const auto work = [&](unsigned t) {
            for (int z = int(t); z < o.size; z += int(threads)) {
                for (int y = 0; y < o.size; ++y) {
                    for (int x = 0; x < o.size; ++x) {
                        const std::size_t i = (std::size_t(z) * o.size + y) * o.size + x;
                        const dvec3 w = transformPoint(worldFromIndex, dvec3(x, y, z));
                        const std::uint32_t h = hash32(std::uint32_t(i) * 2654435761U ^ hash32(o.seed + 977U * f));
                        const double noise = (double(h & 0xffffU) / 65535.0 - 0.5) * 2.0 * o.noise;
                        const double v = std::clamp(phantomIntensity(w, phi) + noise, 0.0, 1.0);
                        out[i] = std::uint16_t(std::lround(v * 40000.0));
                    }
                }
            }
        };
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
        work(0);
        for (auto& th : pool) th.join();
        seq.frames.push_back(std::move(data));
        if (progress) progress(f + 1, o.phases);
    }
    seq.setEvenPhases();
    return seq;
}

}  // namespace phasecast::fusion
