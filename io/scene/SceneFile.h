// Scene files: the versioned JSON form of a fusion::Scene (modalities with their sources,
// display settings, transfer functions and registrations; camera, clip planes, crop box,
// render settings and playback). docs/SCENE_FORMAT.md describes the format with an example.
//
// Sources are written relative to the scene file's folder and resolved against it when read;
// once read, every layer's `source` (and a tracked plane's calibration) is an absolute path.
// Errors point into the file: InputError(scene, "/modalities/2/opacity", "expected a number in
// [0,1], found 1.5"); a syntax error gives "line L, column C".
#pragma once

#include "fusion/Scene.h"
#include "io/output/OutputFile.h"
#include "io/Progress.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace phasecast::io {

// The "format" tag of a scene file, and the newest version this build reads and writes.
inline constexpr const char* SceneFormatName = "phasecast-scene";

// Checks the numbers of volume and plane modalities (e.g. render::checkLayerCounts), throwing
// std::invalid_argument with the reason.
using LayerCountCheck = std::function<void(std::size_t volumes, std::size_t planes)>;

// Reads a scene and every source it names (volumes, plane sequences, transform files).
// `checkLayerCounts`, when given, sees the modalities' numbers once the file is parsed and
// before any source is read; its refusal is InputError(file, "/modalities", reason).
// Throws InputError; no half-read scene escapes.
fusion::Scene readScene(const std::filesystem::path& file, const Progress& progress = {},
                        const LayerCountCheck& checkLayerCounts = {});

// Writes the scene atomically. Every layer needs a source file (an in-memory layer cannot be
// saved: write its data first, e.g. with io::writeNifti, and set `source`). Registrations,
// poses and transfer functions are written inline, whatever file they were read from.
void writeScene(const fusion::Scene& scene, const std::filesystem::path& file, Overwrite overwrite = Overwrite::Yes);

// The JSON text writeScene would write for a scene saved at `file` (sources relative to its
// folder); for sidecars and tests.
std::string sceneToJsonText(const fusion::Scene& scene, const std::filesystem::path& file);

// Where a source named in a scene file lies: absolute as written, else relative to the scene's
// folder; lexically normalized.
std::filesystem::path resolveScenePath(const std::filesystem::path& sceneFile, const std::string& written);

}  // namespace phasecast::io
