#include "io/scene/PhantomScene.h"

#include "fusion/Clipping.h"
#include "fusion/DefaultScene.h"
#include "io/InputError.h"
#include "io/nifti/NiftiWriter.h"
#include "io/scene/SceneFile.h"
#include "io/VolumeReader.h"

#include <algorithm>
#include <cmath>

namespace phasecast::io {

namespace fs = std::filesystem;
using namespace fusion;

namespace {

PlaneLayer planeLayer(const std::string& name, const fs::path& source, const VolumeSequence& images) {
    PlaneLayer layer = phantomPlaneLayer(name, images);
    layer.source = fs::absolute(source).lexically_normal().string();
    return layer;
}

// The ultrasound visible as the scene opens: the MR (and any 3D ultrasound) cut open along plane
// `plane`, keeping the side away from the camera, so that the plane shows whole in front of the
// cut with the anatomy around and behind it; the MR shaded, so the cut surface reads in depth.
void showUltrasound(Scene& scene, std::size_t plane) {
    const ClipPlane cut = clipAlongPlane(scene, plane, 0.0, scene.camera.eye);
    for (VolumeLayer& v : scene.volumes) v.clipping.planes = {cut};
    scene.volumes[0].shading.enabled = true;
}

// Where progress of one step of `count` goes.
Progress stepProgress(const Progress& progress, int step, int count) {
    return [=](double f, std::string_view what) {
        if (progress) progress((step + std::clamp(f, 0.0, 1.0)) / count, what);
    };
}

}  // namespace

PhantomSceneFiles writePhantomScene(const fs::path& dir, const PhantomSceneOptions& o, const Progress& progress) {
    makeOutputFolder(dir);
    PhantomSceneFiles files;
    files.scene = dir / "scene.json";
    files.mr = dir / "mr.nii.gz";
    files.apical = dir / "us-apical-4-chamber.nii.gz";
    files.shortAxis = dir / "us-short-axis.nii.gz";
    files.volume = dir / "us-3d.nii.gz";
    files.poses = dir / "us-planes.json";
    for (const fs::path& f : {files.scene, files.mr, files.apical, files.shortAxis, files.volume, files.poses})
        checkOutputTarget(f, o.overwrite);
    constexpr int Steps = 5;

    const Progress mrProgress = stepProgress(progress, 0, Steps);
    auto mr = std::make_shared<const VolumeSequence>(makeHeartPhantom(o.mr, [&](int done, int total) {
        mrProgress(0.5 * done / total, "phantom MR");
    }));
    writeNifti(*mr, files.mr, [&](double f, std::string_view) { mrProgress(0.5 + 0.5 * f, "writing mr.nii.gz"); }, o.overwrite,
               o.niftiVersion);

    const CardiacView apical = phantomApicalFourChamber(o.planePixelMm, o.planeSizePixels);
    const CardiacView shortAxis = phantomShortAxis(o.planePixelMm, o.planeSizePixels);
    // Grains of about 1.5 mm: a few pixels across, as in a clinical echo at this depth.
    const SpeckleOptions speckle{true, o.speckleSeed, 1.5};
    if (progress) progress(1.0 / Steps, "simulating the apical four-chamber view");
    const VolumeSequence apicalImages = simulatePhantomView(apical, o.apicalFrames, speckle);
    writeNifti(apicalImages, files.apical, {}, o.overwrite, o.niftiVersion);
    if (progress) progress(2.0 / Steps, "simulating the short-axis view");
    const VolumeSequence shortImages = simulatePhantomView(shortAxis, o.shortAxisFrames, {true, o.speckleSeed + 1, 1.5});
    writeNifti(shortImages, files.shortAxis, {}, o.overwrite, o.niftiVersion);
    writePlanePoses({{apical.name, apical.pose, apical.sector}, {shortAxis.name, shortAxis.pose, shortAxis.sector}},
                    files.poses, o.overwrite);

    if (progress) progress(3.0 / Steps, "simulating the 3D ultrasound");
    SimulatedUltrasoundVolume us = simulatePhantomVolume(o.volume);
    writeNifti(us.sequence, files.volume, {}, o.overwrite, o.niftiVersion);

    if (progress) progress(4.0 / Steps, "writing scene.json");
    Scene scene = sceneForVolume(mr, "MR phantom", fs::absolute(files.mr).lexically_normal().string());
    // From the anterior, a little from the patient's left and above, close enough for the heart
    // to fill the view: both simulated planes are seen at an angle, not edge-on.
    scene.camera.orbit(35.0, 20.0);
    scene.camera.zoom(1.5);
    VolumeLayer volume = phantomUltrasoundLayer(std::move(us), o.volume.spacingMm);
    volume.source = fs::absolute(files.volume).lexically_normal().string();
    scene.volumes.push_back(std::move(volume));
    scene.planes.push_back(planeLayer("apical 4-chamber", files.apical, apicalImages));
    scene.planes.push_back(planeLayer("short axis", files.shortAxis, shortImages));
    showUltrasound(scene, 0);
    writeScene(scene, files.scene, o.overwrite);
    if (progress) progress(1.0, "phantom scene written");
    return files;
}

std::vector<NamedPlanePose> centralPlanePoses(const VolumeSequence& volume) {
    const VolumeGeometry& g = volume.geometry;
    const auto [lo, hi] = g.worldBounds();
    const dvec3 centre = 0.5 * (lo + hi);
    const double extent = glm::length(hi - lo);
    const double pixel = std::max(0.5, std::min(g.spacing.x, g.spacing.y));
    const int size = std::clamp(int(std::ceil(extent / pixel)), 16, 1024);
    // The slice axis of the grid's right-handed twin: a left-handed grid (NIfTI qfac = -1, ACDC)
    // is the same stack with its k order reversed and gets the same planes.
    const dvec3 ax = g.direction[0], ay = g.direction[1], az = glm::normalize(glm::cross(ax, ay));
    const auto pose = [&](const std::string& name, const dvec3& u, const dvec3& v) {
        NamedPlanePose p;
        p.name = name;
        p.pose.uAxis = glm::normalize(u);
        p.pose.vAxis = glm::normalize(v - p.pose.uAxis * glm::dot(v, p.pose.uAxis));
        p.pose.pixelSizeMm = dvec2(pixel);
        p.pose.size = ivec2(size);
        p.pose.origin = centre - (p.pose.uAxis + p.pose.vAxis) * (0.5 * (size - 1) * pixel);
        p.sector.halfAngleDegrees = 45.0;
        return p;
    };
    // The first is the acquired slice plane; the other two cut across the slices.
    return {pose("slice", ax, ay), pose("across-x", ay, az), pose("across-y", ax, az)};
}

SimulatedUltrasoundFiles simulateUltrasoundFromFile(const fs::path& mrFile, const std::vector<NamedPlanePose>& poses,
                                                    const fs::path& outDir, const SpeckleOptions& speckle,
                                                    const Progress& progress, Overwrite overwrite, NiftiVersion niftiVersion) {
    auto mr = std::make_shared<const VolumeSequence>(readVolumeSequence(mrFile, stepProgress(progress, 0, 2)));
    if (mr->components != 1) throw InputError(mrFile, "", "expected a scalar (one component) MR sequence");
    makeOutputFolder(outDir);
    const std::vector<NamedPlanePose> planes = poses.empty() ? centralPlanePoses(*mr) : poses;
    SimulatedUltrasoundFiles files;
    files.scene = outDir / "scene.json";
    files.poses = outDir / "us-planes.json";
    const auto planeFile = [&](std::size_t i) { return outDir / ("us-" + planes[i].name + ".nii.gz"); };
    checkOutputTarget(files.scene, overwrite);
    checkOutputTarget(files.poses, overwrite);
    for (std::size_t i = 0; i < planes.size(); ++i) checkOutputTarget(planeFile(i), overwrite);
    Scene scene = sceneForVolume(mr, mrFile.filename().string(), fs::absolute(mrFile).lexically_normal().string());
    for (std::size_t i = 0; i < planes.size(); ++i) {
        if (progress) progress(0.5 + 0.5 * double(i) / double(planes.size()), "simulating " + planes[i].name);
        UltrasoundSimulation sim;
        sim.pose = planes[i].pose;
        sim.sector = planes[i].sector;
        sim.speckle = speckle;
        sim.speckle.seed = speckle.seed + std::uint32_t(i);
        const VolumeSequence images = simulatePlane(*mr, sim);
        const fs::path file = planeFile(i);
        writeNifti(images, file, {}, overwrite, niftiVersion);
        files.planes.push_back(file);
        scene.planes.push_back(planeLayer(planes[i].name, file, images));
    }
    if (!scene.planes.empty()) showUltrasound(scene, 0);
    writePlanePoses(planes, files.poses, overwrite);
    writeScene(scene, files.scene, overwrite);
    if (progress) progress(1.0, "simulated ultrasound written");
    return files;
}

}  // namespace phasecast::io
