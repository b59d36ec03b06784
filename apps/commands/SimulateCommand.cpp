// phasecast simulate-us MR --out DIR [--poses FILE] [--no-speckle]: ultrasound planes cut from
// a real MR sequence at known poses (ground truth for alignment), with a scene tying them.
#include "Commands.h"

#include "ConsoleProgress.h"

#include "io/InputError.h"
#include "io/PhantomScene.h"
#include "io/PlanePosesFile.h"

#include <cstdio>

namespace phasecast::app {

int runSimulateUs(const SimulateArgs& args) {
    if (!args.overwrite && std::filesystem::exists(args.outDir / "scene.json"))
        throw io::InputError(args.outDir / "scene.json", "", "exists already; not overwriting it (pass --overwrite)");
    std::vector<io::NamedPlanePose> poses;
    if (!args.poses.empty()) poses = io::readPlanePoses(args.poses);
    fusion::SpeckleOptions speckle;
    speckle.enabled = args.speckle;
    ConsoleProgress progress;
    const io::SimulatedUltrasoundFiles files =
        io::simulateUltrasoundFromFile(args.mr, poses, args.outDir, speckle, std::ref(progress));
    progress.finish();
    std::printf("wrote %zu simulated plane sequence(s), their poses (%s) and %s\n", files.planes.size(),
                files.poses.string().c_str(), files.scene.string().c_str());
    return 0;
}

}  // namespace phasecast::app
