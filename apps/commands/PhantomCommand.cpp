// phasecast phantom --out DIR [--size N] [--phases P]: the built-in beating-heart phantom as a
// 4D NIfTI (DIR/mr.nii.gz) with simulated ultrasound of it (two plane sequences, a 3D sequence
// with its per-phase registration), their ground-truth poses and DIR/scene.json tying them.
#include "Commands.h"

#include "ConsoleProgress.h"

#include "io/InputError.h"
#include "io/PhantomScene.h"

#include <cstdio>

namespace phasecast::app {

int runPhantom(const PhantomArgs& args) {
    ConsoleProgress progress;
    io::PhantomSceneOptions o;
    o.overwrite = args.overwrite ? io::Overwrite::Yes : io::Overwrite::No;
    o.mr.size = args.size;
    o.mr.phases = args.phases;
    const io::PhantomSceneFiles files = io::writePhantomScene(args.outDir, o, std::ref(progress));
    progress.finish();
    std::printf("wrote the phantom (%d^3 voxels, %d phases, uint16) and simulated ultrasound:\n  %s\n  %s\n  %s\n  %s\n  %s\n  %s\n",
                args.size, args.phases, files.scene.string().c_str(), files.mr.string().c_str(),
                files.apical.string().c_str(), files.shortAxis.string().c_str(), files.volume.string().c_str(),
                files.poses.string().c_str());
    return 0;
}

}  // namespace phasecast::app
