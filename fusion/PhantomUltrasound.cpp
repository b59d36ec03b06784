#include "fusion/PhantomUltrasound.h"

#include "fusion/Phantom.h"
#include "fusion/Speckle.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace phasecast::fusion {

namespace {
constexpr double Pi = 3.14159265358979323846;
}

PhantomHeartGeometry phantomHeartGeometry() {
    // These mirror phantomIntensity() in Phantom.cpp (a test checks that they still agree):
    // LV at (8, 0, 0) with outer radii (30, 30, 46) about axes rz(35 deg) * rx(-25 deg), whose
    // third column runs from the apex to the base.
    const dmat4 rz = glm::rotate(dmat4(1.0), glm::radians(35.0), dvec3(0, 0, 1));
    const dmat4 rx = glm::rotate(dmat4(1.0), glm::radians(-25.0), dvec3(1, 0, 0));
    const dmat3 axes(rz * rx);
    return {dvec3(8.0, 0.0, 0.0), dvec3(-18.0, -6.0, 4.0), -glm::normalize(axes[2]), 46.0};
}

namespace {

// A pose whose top-centre pixel sits at the probe, beam along +v.
PlanePose poseFromProbe(const dvec3& probe, const dvec3& beam, const dvec3& lateral, double pixelMm, int size) {
    PlanePose pose;
    pose.vAxis = glm::normalize(beam);
    pose.uAxis = glm::normalize(lateral - pose.vAxis * glm::dot(lateral, pose.vAxis));
    pose.pixelSizeMm = dvec2(pixelMm);
    pose.size = ivec2(size);
    pose.origin = probe - pose.uAxis * (0.5 * (size - 1) * pixelMm);
    return pose;
}

}  // namespace

CardiacView phantomApicalFourChamber(double pixelSizeMm, int sizePixels) {
    const PhantomHeartGeometry h = phantomHeartGeometry();
    // The probe lies 8 mm beyond the apex (the chest wall); the plane holds the long axis and
    // the RV centre, so that both ventricles are cut along their length.
    const dvec3 probe = h.lvCentre + h.baseToApex * (h.lvHalfLengthMm + 8.0);
    CardiacView view{"apical-4-chamber", poseFromProbe(probe, -h.baseToApex, h.rvCentre - h.lvCentre, pixelSizeMm, sizePixels), {}};
    view.sector.halfAngleDegrees = 40.0;
    view.sector.nearMm = 2.0;
    return view;
}

CardiacView phantomShortAxis(double pixelSizeMm, int sizePixels) {
    const PhantomHeartGeometry h = phantomHeartGeometry();
    // Beam from anterior (LPS -y) to posterior, projected into the plane across the long axis.
    const dvec3 posterior(0.0, 1.0, 0.0);
    const dvec3 beam = glm::normalize(posterior - h.baseToApex * glm::dot(posterior, h.baseToApex));
    const dvec3 probe = h.lvCentre - beam * 60.0;
    CardiacView view{"short-axis", poseFromProbe(probe, beam, glm::cross(h.baseToApex, beam), pixelSizeMm, sizePixels), {}};
    view.sector.halfAngleDegrees = 35.0;
    view.sector.nearMm = 2.0;
    return view;
}

VolumeSequence simulatePhantomView(const CardiacView& view, int frames, const SpeckleOptions& speckle) {
    if (frames < 1 || frames > 512) throw std::invalid_argument("frames: expected 1 to 512");
    std::vector<double> phases(frames);
    for (int k = 0; k < frames; ++k) phases[k] = double(k) / frames;
    UltrasoundSimulation sim;
    sim.pose = view.pose;
    sim.sector = view.sector;
    sim.speckle = speckle;
    sim.valueLo = 0.0;
    sim.valueHi = 1.0;
    VolumeSequence out = simulatePlane(phantomIntensity, phases, sim);
    out.frameTimeMs = 1000.0 / frames;  // one beat per second, as the MR phantom
    return out;
}

dmat4 phantomProbeMotion(double phi) {
    // A rigid offset that a per-phase registration must undo: about 5 mm and 6 degrees, varying
    // by +-2 mm and +-2 degrees over the beat (probe and breathing motion), about the LV centre.
    const double a = 2.0 * Pi * phi;
    const dvec3 centre = phantomHeartGeometry().lvCentre;
    const dvec3 shift = dvec3(3.0, -2.0, 2.5) + 2.0 * dvec3(std::sin(a), std::cos(a) - 1.0, std::sin(a + 1.0));
    const double angle = glm::radians(6.0 + 2.0 * std::sin(a));
    const dmat4 rotation = glm::rotate(dmat4(1.0), angle, glm::normalize(dvec3(1.0, 2.0, 3.0)));
    return glm::translate(dmat4(1.0), centre + shift) * rotation * glm::translate(dmat4(1.0), -centre);
}

SimulatedUltrasoundVolume simulatePhantomVolume(const PhantomVolumeOptions& o) {
    if (o.frames < 1 || o.frames > 256) throw std::invalid_argument("frames: expected 1 to 256");
    if (o.size < 4 || o.size > 512) throw std::invalid_argument("size: expected 4 to 512 voxels");
    if (!(o.spacingMm > 0.0)) throw std::invalid_argument("spacing: must be positive");
    const PhantomHeartGeometry h = phantomHeartGeometry();
    // In the probe's own world the transducer sits 10 mm beyond the apex, looking to the base.
    const dvec3 probe = h.lvCentre + h.baseToApex * (h.lvHalfLengthMm + 10.0);
    const dvec3 beam = -h.baseToApex;
    const PlanePose lateral = phantomApicalFourChamber().pose;
    const dvec3 u = glm::normalize(lateral.uAxis - beam * glm::dot(lateral.uAxis, beam));
    const dvec3 w = glm::cross(beam, u);

    SimulatedUltrasoundVolume out;
    VolumeSequence& seq = out.sequence;
    seq.geometry.dims = ivec3(o.size);
    seq.geometry.spacing = dvec3(o.spacingMm);
    seq.geometry.direction = dmat3(u, w, beam);  // right-handed: cross(u, w) = beam
    seq.geometry.origin = probe - (u + w) * (0.5 * (o.size - 1) * o.spacingMm);
    seq.scalarType = ScalarType::UInt8;
    seq.frameTimeMs = 1000.0 / o.frames;
    const double cosHalf = std::cos(glm::radians(o.coneHalfAngleDegrees));

    const dmat4 worldFromIndex = seq.geometry.worldFromIndex();
    const std::size_t n = seq.geometry.voxelCount();
    const int radius = speckleRadius(o.speckle.correlationMm, o.spacingMm);
    const unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    for (int f = 0; f < o.frames; ++f) {
        const double phi = double(f) / o.frames;
        const dmat4 referenceFromModality = phantomProbeMotion(phi);
        std::vector<float> speckle;
        if (o.speckle.enabled) speckle = speckleField(seq.geometry.dims, ivec3(radius), o.speckle.seed * 131U + f);
        auto data = std::make_shared<std::vector<std::byte>>(n);
        auto* dst = reinterpret_cast<std::uint8_t*>(data->data());
        const auto work = [&](unsigned t) {
            for (int z = int(t); z < o.size; z += int(threads))
                for (int y = 0; y < o.size; ++y)
                    for (int x = 0; x < o.size; ++x) {
                        const std::size_t i = (std::size_t(z) * o.size + y) * o.size + x;
                        const dvec3 m = transformPoint(worldFromIndex, dvec3(x, y, z));
                        const dvec3 ray = m - probe;
                        const double depth = glm::dot(ray, beam);
                        if (depth <= 0.0 || depth < cosHalf * glm::length(ray)) {
                            dst[i] = 0;
                            continue;
                        }
                        double v = o.echo.brightness(phantomIntensity(transformPoint(referenceFromModality, m), phi));
                        if (!speckle.empty()) v *= speckle[i];
                        dst[i] = std::uint8_t(1 + std::lround(254.0 * std::clamp(v, 0.0, 1.0)));
                    }
        };
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
        work(0);
        for (auto& th : pool) th.join();
        seq.frames.push_back(std::move(data));
        out.registration.phases.push_back(phi);
        out.registration.referenceFromModality.push_back(referenceFromModality);
    }
    seq.setEvenPhases();
    seq.validate();
    out.registration.validate();
    return out;
}

PlaneLayer phantomPlaneLayer(const std::string& name, VolumeSequence images) {
    PlaneLayer layer;
    layer.name = name;
    // No pose: the image geometry places every pixel on its plane in the MR world.
    layer.images = std::make_shared<const VolumeSequence>(std::move(images));
    layer.window = 254.0;
    layer.level = 128.0;
    layer.opacity = 0.85;
    return layer;
}

VolumeLayer phantomUltrasoundLayer(SimulatedUltrasoundVolume us, double spacingMm) {
    VolumeLayer volume;
    volume.name = "3D ultrasound";
    volume.transferFunction = TransferFunction::ultrasound(0.0, 255.0);
    volume.transferFunction.unitDistanceMm = spacingMm;
    volume.opacity = 0.6;
    volume.registration = std::move(us.registration);
    volume.sequence = std::make_shared<const VolumeSequence>(std::move(us.sequence));
    return volume;
}

}  // namespace phasecast::fusion
