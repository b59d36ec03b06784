#include "fusion/registration/SimulatedTrials.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace phasecast::fusion {

UltrasoundSimulation obliqueTrialPlane(const VolumeSequence& mr, double sizeMm, double pixelMm, std::uint32_t speckleSeed) {
    const VolumeGeometry& g = mr.geometry;
    const auto [lo, hi] = g.worldBounds();
    const dvec3 centre = 0.5 * (lo + hi);
    // The slice axis of the grid's right-handed twin (as io::centralPlanePoses takes it): a
    // left-handed grid (NIfTI qfac = -1, kept as stored) is the same stack with its k order
    // reversed and must get the same plane, not one with its beam and fan apex mirrored.
    const dvec3 ax = g.direction[0], ay = g.direction[1], az = glm::normalize(glm::cross(ax, ay));
    UltrasoundSimulation sim;
    PlanePose& p = sim.pose;
    // Columns run 30 degrees off the first image axis; depth goes down the slice axis at 50
    // degrees from it, so that the beam crosses several 10 mm slices.
    p.uAxis = glm::normalize(std::cos(glm::radians(30.0)) * ax + std::sin(glm::radians(30.0)) * ay);
    const dvec3 across = glm::normalize(glm::cross(az, p.uAxis));
    p.vAxis = glm::normalize(std::cos(glm::radians(50.0)) * az + std::sin(glm::radians(50.0)) * across);
    p.pixelSizeMm = dvec2(pixelMm);
    p.size = ivec2(int(std::lround(sizeMm / pixelMm)));
    p.origin = centre - (p.uAxis + p.vAxis) * (0.5 * (p.size.x - 1) * pixelMm);
    sim.sector.halfAngleDegrees = 40.0;
    sim.speckle.seed = speckleSeed;
    return sim;
}

dmat4 randomRigidOffset(std::uint32_t seed, const dvec3& centre, const TrialOptions& o) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto direction = [&] {
        // Uniform on the sphere: z uniform in [-1, 1], azimuth uniform.
        const double z = 2.0 * unit(rng) - 1.0, a = 2.0 * M_PI * unit(rng);
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        return dvec3(r * std::cos(a), r * std::sin(a), z);
    };
    const dvec3 t = direction() * (o.minMm + (o.maxMm - o.minMm) * unit(rng));
    const dvec3 axis = direction();
    const double angle = glm::radians(o.minDegrees + (o.maxDegrees - o.minDegrees) * unit(rng));
    return glm::translate(dmat4(1.0), centre + t) * glm::mat4_cast(glm::angleAxis(angle, axis)) * glm::translate(dmat4(1.0), -centre);
}

std::vector<TrialResult> runSimulatedTrials(const VolumeSequence& mr, std::size_t frame, const UltrasoundSimulation& sim,
                                            const TrialOptions& o) {
    if (frame >= mr.frameCount()) throw std::invalid_argument("trials: no such MR frame");
    // The plane is cut from this frame alone (sharing its voxels).
    VolumeSequence one = mr;
    one.frames = {mr.frames[frame]};
    one.framePhases = {mr.framePhases[frame]};
    one.endDiastoleFrame = one.endSystoleFrame = -1;
    const VolumeSequence images = simulatePlane(one, sim);
    // The simulated pixels already sit at the true pose: the answer is the identity.
    MovingFrame moving;
    moving.images = &images;
    moving.modalityFromIndex = images.geometry.worldFromIndex();
    moving.sector.resize(images.geometry.voxelCount());
    for (std::size_t i = 0; i < moving.sector.size(); ++i) moving.sector[i] = images.value(0, i) != 0.0;
    const MovingGrid full = movingGrid(images, 0, moving.modalityFromIndex, moving.sector, 1);
    std::vector<dvec3> sectorPoints;
    for (std::size_t i = 0; i < full.points.size(); ++i)
        if (full.mask[i]) sectorPoints.push_back(full.points[i]);
    dvec3 centre(0.0);
    for (const dvec3& p : sectorPoints) centre += p;
    centre /= double(sectorPoints.size());

    const FixedVolume fixed(one, 0, metricNeedsGradient(o.registration.metric));
    std::vector<TrialResult> results;
    for (int t = 0; t < o.trials; ++t) {
        const dmat4 start = randomRigidOffset(o.seed + std::uint32_t(t), centre, o);
        const IntensityRegistrationResult fit = registerFrame(fixed, moving, start, o.registration);
        TrialResult r;
        const PoseDifference before = poseDifference(start, dmat4(1.0), sectorPoints);
        const PoseDifference after = poseDifference(fit.referenceFromModality, dmat4(1.0), sectorPoints);
        r.startMm = before.rmsMm, r.startDegrees = before.degrees;
        r.errorMm = after.rmsMm, r.errorDegrees = after.degrees;
        r.seconds = fit.seconds;
        r.evaluations = fit.evaluations;
        r.recovered = r.errorMm <= o.toleranceMm && r.errorDegrees <= o.toleranceDegrees;
        results.push_back(r);
    }
    return results;
}

}  // namespace phasecast::fusion
