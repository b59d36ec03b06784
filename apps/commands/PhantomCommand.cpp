// phasecast phantom --out DIR [--size N] [--phases P]: the built-in beating-heart phantom as a
// 4D NIfTI (DIR/phantom.nii.gz).
#include "Commands.h"

#include "ConsoleProgress.h"
#include "SceneLoading.h"

#include "fusion/Phantom.h"
#include "io/InputError.h"
#include "io/NiftiWriter.h"

#include <cstdio>

namespace phasecast::app {

int runPhantom(const PhantomArgs& args) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(args.outDir, ec);
    if (!fs::is_directory(args.outDir)) throw io::InputError(args.outDir, "--out", "cannot create the output folder");
    const fs::path target = args.outDir / "phantom.nii.gz";
    if (!args.overwrite && fs::exists(target)) throw io::InputError(target, "", "exists already; not overwriting it (pass --overwrite)");
    ConsoleProgress progress;
    fusion::PhantomOptions po;
    po.size = args.size;
    po.phases = args.phases;
    const fusion::VolumeSequence seq = fusion::makeHeartPhantom(po, [&](int d, int t) { progress(double(d) / t, "building the phantom"); });
    io::writeNifti(seq, target, std::ref(progress));
    progress.finish();
    std::printf("wrote %s (%d^3 voxels, %d phases, uint16)\n", target.string().c_str(), args.size, args.phases);
    return 0;
}

}  // namespace phasecast::app
