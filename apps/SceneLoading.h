// What the subcommands open: a scene file (.json) or any single volume/image-sequence file,
// and the built-in demo (the procedural beating heart).
#pragma once

#include "fusion/Scene.h"
#include "io/Progress.h"

#include <filesystem>

namespace phasecast::app {

// Throws io::InputError for a bad file (exit 3).
fusion::Scene loadScene(const std::filesystem::path& fileOrScene, const io::Progress& progress = {});

struct DemoOptions {
    int size = 128;   // voxels per axis of the MR phantom
    int phases = 20;
};
fusion::Scene demoScene(const DemoOptions& options = {}, const io::Progress& progress = {});

}  // namespace phasecast::app
