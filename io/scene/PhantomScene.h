// Demo data with ground truth, as files: the beating-heart phantom MR, simulated 2D ultrasound
// planes (apical four-chamber, short axis) and a simulated 3D ultrasound sequence with its
// per-phase registration, tied together by a scene file. And simulated planes cut from any
// real MR file (e.g. the ACDC cines) at poses the user gives, for a fusion with a known answer.
#pragma once

#include "fusion/Phantom.h"
#include "fusion/PhantomUltrasound.h"
#include "io/nifti/NiftiWriter.h"
#include "io/scene/PlanePosesFile.h"
#include "io/Progress.h"

#include <filesystem>
#include <vector>

namespace phasecast::io {

struct PhantomSceneOptions {
    fusion::PhantomOptions mr;              // 64^3, 20 phases by default
    int apicalFrames = 30;                  // the planes have their own frame counts,
    int shortAxisFrames = 24;               // as echo runs faster than MR
    double planePixelMm = 0.6;
    int planeSizePixels = 224;
    fusion::PhantomVolumeOptions volume;    // 13 frames, 40^3 at 3 mm
    std::uint32_t speckleSeed = 1;
    Overwrite overwrite = Overwrite::Yes;   // replace files of these names (the demo cache does)
    NiftiVersion niftiVersion = NiftiVersion::Auto;  // of every .nii.gz written
};

struct PhantomSceneFiles {
    std::filesystem::path scene;   // DIR/scene.json
    std::filesystem::path mr;      // DIR/mr.nii.gz
    std::filesystem::path apical;  // DIR/us-apical-4-chamber.nii.gz
    std::filesystem::path shortAxis;  // DIR/us-short-axis.nii.gz
    std::filesystem::path volume;  // DIR/us-3d.nii.gz
    std::filesystem::path poses;   // DIR/us-planes.json: the planes' poses (ground truth)
};

// Writes the files into `dir` (created if needed). With overwrite No, an existing file of these
// names is refused (OutputError) before anything is computed or written.
PhantomSceneFiles writePhantomScene(const std::filesystem::path& dir, const PhantomSceneOptions& options = {},
                                    const Progress& progress = {});

// Poses through the centre of a volume: the volume's own slice plane (short axis for ACDC)
// and two planes containing its slice axis, each big enough to cover the volume, with a fan.
std::vector<NamedPlanePose> centralPlanePoses(const fusion::VolumeSequence& volume);

struct SimulatedUltrasoundFiles {
    std::filesystem::path scene;               // DIR/scene.json: the MR and the planes
    std::filesystem::path poses;               // DIR/us-planes.json (ground truth)
    std::vector<std::filesystem::path> planes; // DIR/us-NAME.nii.gz, one per pose
};

// Reads an MR sequence, cuts a plane sequence (one frame per MR frame) at every pose, or at
// centralPlanePoses() when `poses` is empty, and writes them with a scene into `outDir`. Every
// target is checked (io/output/OutputFile.h) before the first plane is cut: none may be the MR.
SimulatedUltrasoundFiles simulateUltrasoundFromFile(const std::filesystem::path& mrFile,
                                                    const std::vector<NamedPlanePose>& poses,
                                                    const std::filesystem::path& outDir,
                                                    const fusion::SpeckleOptions& speckle = {},
                                                    const Progress& progress = {},
                                                    Overwrite overwrite = Overwrite::Yes,
                                                    NiftiVersion niftiVersion = NiftiVersion::Auto);

}  // namespace phasecast::io
