// phasecast export SCENE --out DIR [--overwrite] [--markups FILE.mrk.json]...: the scene as Slicer
// and PLUS files (volume sequences as .seq.nrrd, planes with their poses as .igs.mha,
// registrations as ITK .tfm, measurements as Slicer line and angle markups) and a
// scene file that reads them back (io/scene/SceneExport.h; docs/FILE_FORMATS.md, "Export"). Every file
// goes through the output module: a refused target or a failed write is io::OutputError, exit 5.
#include "Commands.h"
#include "commands/CommandLine.h"
#include "SceneLoading.h"

#include "io/scene/MeasurementMarkups.h"
#include "io/scene/SceneExport.h"
#include "io/scene/SceneFile.h"

#include <cstdio>

#include <CLI/CLI.hpp>

#include <memory>

namespace phasecast::app {

int runExport(const ExportArgs& args) {
    // A scene file, or an image file made into a scene as `render` does.
    fusion::Scene scene = loadScene(args.scene);
    io::addMeasurementMarkups(scene, args.markups);  // written with the scene's as measurements.mrk.json
    warnPlanesWithoutScale(scene);  // its PLUS file holds the assumed cardiac depth
    const io::ExportedScene out = io::exportScene(scene, args.outDir, args.overwrite ? io::Overwrite::Yes : io::Overwrite::No);
    for (const auto& f : out.files) std::printf("%s\n", f.string().c_str());
    return 0;
}

Command addExportCommand(CLI::App& cli, SharedOptions& shared) {
    auto args = std::make_shared<ExportArgs>();
    ExportArgs& a = *args;
    auto* cmd = cli.add_subcommand("export", "write a scene as Slicer/PLUS files (.seq.nrrd, .igs.mha, .tfm) and a scene that reads them");
    cmd->add_option("scene", a.scene, "scene file, or an image file (opened as render opens it)")->required();
    cmd->add_option("--out", a.outDir, "output folder")->required();
    cmd->add_flag("--overwrite", a.overwrite, "replace existing files");
    cmd->add_option("--markups", a.markups, "3D Slicer markups (.mrk.json): lines and angles added to the scene's measurements (repeatable)");
    addMemoryBudgetOption(*cmd, shared);
    return {cmd, [args] { return runExport(*args); }};
}

}  // namespace phasecast::app
