// phasecast export SCENE --out DIR [--overwrite] [--markups FILE.mrk.json]...: the scene as Slicer
// and PLUS files (volume sequences as .seq.nrrd, planes with their poses as .igs.mha,
// registrations as ITK .tfm, measurements as Slicer line and angle markups) and a
// scene file that reads them back (io/scene/SceneExport.h; docs/FILE_FORMATS.md, "Export"). Every file
// goes through the output module: a refused target or a failed write is io::OutputError, exit 5.
#include "Commands.h"
#include "SceneLoading.h"

#include "io/scene/MeasurementMarkups.h"
#include "io/scene/SceneExport.h"
#include "io/scene/SceneFile.h"

#include <cstdio>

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

}  // namespace phasecast::app
