#include "fusion/registration/RealPairTrials.h"

#include "fusion/SimulatedUltrasound.h"

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

namespace phasecast::fusion {

MovingFrame ultrasoundVolumeFrame(const VolumeSequence& us) {
    MovingFrame m;
    m.images = &us;
    m.modalityFromIndex = us.geometry.worldFromIndex();
    m.sector.resize(us.geometry.voxelCount());
    for (std::size_t i = 0; i < m.sector.size(); ++i) m.sector[i] = us.value(0, i) != 0.0;
    return m;
}

std::vector<dvec3> supportPoints(const MovingFrame& frame, int stride) {
    const ivec3 dims = frame.images->geometry.dims;
    std::vector<dvec3> points;
    for (int z = 0; z < dims.z; z += stride)
        for (int y = 0; y < dims.y; y += stride)
            for (int x = 0; x < dims.x; x += stride) {
                const std::size_t i = (std::size_t(z) * dims.y + y) * dims.x + x;
                if (frame.sector.empty() || frame.sector[i]) points.push_back(transformPoint(frame.modalityFromIndex, dvec3(x, y, z)));
            }
    return points;
}

dvec3 centroid(const std::vector<dvec3>& points) {
    if (points.empty()) throw std::invalid_argument("trials: no support points");
    dvec3 sum(0.0);
    for (const dvec3& p : points) sum += p;
    return sum / double(points.size());
}

namespace {

// A unit vector uniform on the sphere.
dvec3 randomDirection(std::mt19937& rng) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double z = 2.0 * unit(rng) - 1.0, a = 2.0 * M_PI * unit(rng);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return dvec3(r * std::cos(a), r * std::sin(a), z);
}

}  // namespace

void reslicePlane(const VolumeSequence& us, std::uint32_t seed, double sizeMm, double pixelMm, double minShare, ReslicedPlane& out) {
    const MovingFrame volume = ultrasoundVolumeFrame(us);
    const std::vector<dvec3> support = supportPoints(volume, 2);
    const dvec3 middle = centroid(support);
    // Candidate centres: support voxels within 10 mm of the centroid (the whole support if none).
    std::vector<dvec3> near;
    for (const dvec3& p : support)
        if (glm::length(p - middle) < 10.0) near.push_back(p);
    if (near.empty()) near = support;
    std::mt19937 rng(seed);
    const TrilinearSampler sample(us);
    const int n = std::max(8, int(std::lround(sizeMm / pixelMm)));
    for (int attempt = 0; attempt < 100; ++attempt) {
        const dvec3 centre = near[std::uniform_int_distribution<std::size_t>(0, near.size() - 1)(rng)];
        const dvec3 normal = randomDirection(rng);
        const dvec3 helper = std::abs(normal.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
        PlanePose pose;
        pose.uAxis = glm::normalize(glm::cross(helper, normal));
        pose.vAxis = glm::normalize(glm::cross(normal, pose.uAxis));
        pose.pixelSizeMm = dvec2(pixelMm);
        pose.size = ivec2(n);
        pose.origin = centre - (pose.uAxis + pose.vAxis) * (0.5 * (n - 1) * pixelMm);
        out.images = VolumeSequence{};
        out.images.geometry = planeGeometry(pose, pixelMm);
        out.images.scalarType = ScalarType::Float32;
        auto data = std::make_shared<std::vector<std::byte>>(std::size_t(n) * n * sizeof(float));
        std::vector<std::uint8_t> sector(std::size_t(n) * n);
        std::size_t inside = 0;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const float v = float(sample(0, pose.pixelCentre(i, j), 0.0));
                std::memcpy(data->data() + (std::size_t(j) * n + i) * sizeof(float), &v, sizeof v);
                inside += sector[std::size_t(j) * n + i] = v != 0.0f;
            }
        out.supportShare = double(inside) / double(sector.size());
        if (out.supportShare < minShare) continue;
        out.images.frames.push_back(data);
        out.images.framePhases = {0.0};
        out.frame.images = &out.images;
        out.frame.modalityFromIndex = out.images.geometry.worldFromIndex();
        out.frame.sector = std::move(sector);
        out.centre = centre;
        return;
    }
    throw std::invalid_argument("trials: no plane through the ultrasound's support covers enough of it");
}

}  // namespace phasecast::fusion
