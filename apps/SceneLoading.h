// What the subcommands open: a scene file (.json) or any single volume/image-sequence file,
// and the built-in demo (the procedural beating heart).
#pragma once

#include "fusion/Scene.h"
#include "io/Progress.h"

#include <filesystem>
#include <memory>

namespace phasecast::app {

// A scene file, refused before any of its sources is read when it holds more modalities than
// the renderer draws (render::checkLayerCounts). Throws io::InputError (exit 3).
fusion::Scene readSceneFile(const std::filesystem::path& scene, const io::Progress& progress = {});
// Throws io::InputError for a bad file (exit 3). An ultrasound image file (a colour or DICOM
// ultrasound cine, a PLUS sequence) becomes a plane-only scene (planeOnlyScene), any other
// file the scene of one volume (sceneOfSequence).
fusion::Scene loadScene(const std::filesystem::path& fileOrScene, const io::Progress& progress = {});
// Prints io::pixelScaleWarnings on stderr, once per plane without a scale: after the scene is
// read (and its progress line finished), so that a plane the scene gives a scale says nothing.
void warnPlanesWithoutScale(const fusion::Scene& scene);

// The scene of one volume file's sequence (what loadScene makes of a file that is not a scene):
// the sequence needs only frame 0 (the transfer function is fitted to it).
fusion::Scene sceneOfSequence(std::shared_ptr<const fusion::VolumeSequence> sequence, const std::filesystem::path& file);

// The scene of one plane: a 2D cine at its scale (the assumed cardiac depth without one) with its
// fan detected, or a PLUS sequence (read from `file`; `images` unused) with its poses where
// the file chains Image to Reference, paused on its first frame: a sweep is not a heart cycle.
fusion::Scene planeOnlyScene(const std::filesystem::path& file, std::shared_ptr<const fusion::VolumeSequence> images,
                             const io::Progress& progress = {});

// The built-in demo: the beating-heart phantom MR with simulated 2D ultrasound planes and a 3D
// ultrasound sequence registered per phase (io::writePhantomScene), made once into the user's
// cache folder and read from there as a scene file.
struct DemoOptions {
    int size = 128;   // voxels per axis of the MR phantom
    int phases = 20;
};
std::filesystem::path demoScenePath(const DemoOptions& options = {}, const io::Progress& progress = {});
fusion::Scene demoScene(const DemoOptions& options = {}, const io::Progress& progress = {});

}  // namespace phasecast::app
