// phasecast-gpu: the benchmark on the built-in phantom or on a volume file, in a binary that
// needs only libepoxy, the GL loaders, zlib and libdeflate, for GPU machines that have none of
// phasecast's other libraries.
//   phasecast-gpu bench [FILE] [--size WxH] [--volume N] [--phases P] [--frames F] [--step S]
//                       [--modes static,beating,reupload,streamed,beating-paced,streamed-paced] [--ceiling] [--fused [--without-mr]] [--shading]
//                       [--no-skip] [--single-step] [--layout L] [--tiles 8x8,16x16,...] [--json FILE [--overwrite]]
//   phasecast-gpu regmetric MR US [--evaluations N] [--planes P] [--no-volume] [--json FILE [--overwrite]]
//     the registration metric on the GPU (apps/bench/RegistrationBench.h): a real MR-US pair
//     (RESECT case 24) registered in 3D and as 2D planes from a warm start, timed.
//   phasecast-gpu live [--seconds S] [--size WxH[xD] --rate HZ] [--json FILE [--overwrite]]
// FILE: a NIfTI, MetaImage or NRRD cine (io/VolumeFileReader.h), in the scene `phasecast render
// FILE` draws (fusion/DefaultScene: its camera and transfer function); without it the phantom.
// Exit codes as phasecast's (apps/ExitCode.h): 5 when the JSON could not be written.
// The VTK figures come from the separate phasecast-vtk-peer (apps/bench/vtkpeer).
#include "bench/GpuCommands.h"
#include "ExitCode.h"

#include <CLI/CLI.hpp>

#include <vector>

int main(int argc, char** argv) {
    CLI::App app{"phasecast-gpu: ray-caster benchmark on the procedural beating-heart phantom or a volume file"};
    app.require_subcommand(1);
    using namespace phasecast::bench;
    const std::vector<GpuCommand> commands = {addBenchCommand(app), addRegMetricCommand(app), addLiveCommand(app)};
    const GpuCommand* parsed = nullptr;
    try {
        app.parse(argc, argv);
        for (const GpuCommand& c : commands)
            if (c.app->parsed()) parsed = &c;
        parsed->check();
    } catch (const CLI::ParseError& e) {
        return phasecast::app::parseFailureExit(app, e);
    }
    return phasecast::app::runCommand("phasecast-gpu", parsed->run);
}
