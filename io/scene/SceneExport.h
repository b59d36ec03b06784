// `phasecast export SCENE --out DIR`: a scene as files 3D Slicer and PLUS read, plus a scene
// file that reads them back as the same scene. Each volume layer becomes a Slicer sequence
// (.seq.nrrd), each plane layer a PLUS sequence metafile (.igs.mha) with its pose per frame as
// ImageToReference, each registration ITK transform files (.tfm, one per phase; the modality is
// ITK's moving image, the reference the fixed one, as Slicer saves a transform). DIR/scene.json
// names them all (registrations by file, frame phases inline, planes "tracked" in Reference).
// What the written files cannot carry goes into the scene: ED/ES as playback phases (an ACDC
// Info.cfg stays behind). A plane's user calibration is in its file (the pixel size in
// ImageToReference, the marked beat as its frames), so the exported scene has none. Landmark
// pairs go out as Slicer markups besides, and the measurements as DIR/measurements.mrk.json
// (Slicer line and angle markups, io/scene/MeasurementMarkups.h).
#pragma once

#include "fusion/Scene.h"
#include "io/output/OutputFile.h"

#include <filesystem>
#include <vector>

namespace phasecast::io {

struct ExportedScene {
    std::filesystem::path scene;               // DIR/scene.json
    std::vector<std::filesystem::path> files;  // every file written, the scene last
};

// Writes into `outDir` (created if needed) through the output module (io/output/OutputFile.h).
// Every target is checked before the first file is written: one that exists is replaced only with
// Overwrite::Yes (and only a regular file), and none may be an input of the command (the scene's
// sources). Throws OutputError (exit 5) when a target is refused or a file cannot be written.
ExportedScene exportScene(const fusion::Scene& scene, const std::filesystem::path& outDir, Overwrite overwrite);

}  // namespace phasecast::io
