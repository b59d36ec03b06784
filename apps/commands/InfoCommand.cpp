// phasecast info FILE... [--json] [--calibration XML] [--bpm N] [--voxel I J K [F]]: what each file holds, where it
// sits in the LPS world and where its frame phases came from (io/Describe.h; docs/FILE_FORMATS.md).
#include "Commands.h"

#include "io/Describe.h"

#include <cstdio>
#include <iostream>

namespace phasecast::app {

int runInfo(const InfoArgs& args) {
    io::TrackedSequenceOptions options;
    options.calibration = args.calibration;
    options.heartRateBpm = args.bpm;
    nlohmann::json all = nlohmann::json::array();
    for (const auto& f : args.files) all.push_back(io::describe(f, options, args.voxel));
    if (args.json) {
        std::cout << all.dump(2) << "\n";
        return 0;
    }
    for (const auto& j : all) std::cout << io::describeText(j) << "\n";
    return 0;
}

}  // namespace phasecast::app
