#include "commands/LiveCommands.h"
#include "commands/CommandLine.h"

#include <CLI/CLI.hpp>

#include <memory>

namespace phasecast::app {

Command addReplayCommand(CLI::App& cli) {
    auto args = std::make_shared<ReplayArgs>();
    ReplayArgs& r = *args;
    auto* replay = cli.add_subcommand("replay", "send a PLUS sequence over OpenIGTLink as PLUS Server would (a server peers connect to)");
    auto* source = replay->add_option("source", r.source, "PLUS sequence (.igs.mha, .seq.mha, .igs.nrrd)");
    auto* synthetic = replay->add_option("--synthetic", r.synthetic, "instead of a file: a uint8 test pattern WxH or WxHxD, stamped with the steady clock (benchmarks)");
    source->excludes(synthetic);
    replay->add_option("--igtl-listen", r.port, "port to serve on (0: a free port, printed)")->required()->check(CLI::Range(0, 65535));
    replay->add_option("--rate", r.rate, "frames per second, 0 as fast as the peers take them (default: the sequence's own timestamps)")->check(CLI::Range(0.0, 10000.0));
    replay->add_flag("--loop", r.loop, "start over at the end, timestamps going on");
    replay->add_option("--calibration", r.calibration, "PLUS device-set XML or transform file (ImageToProbe): images posed in --world");
    replay->add_option("--world", r.world, "coordinate frame of the image poses (device Image_<world>)")->capture_default_str();
    replay->add_option("--frames", r.maxFrames, "stop after this many frames")->check(CLI::Range(1, 100000000));
    replay->add_option("--wait", r.waitSeconds, "give up when no peer connects within this many seconds")->check(CLI::Range(0.0, 1e6));
    replay->add_option("--ecg", r.ecg, "WFDB record (.hea): send its ECG as SENSOR messages (device ECG), one a sample at its own time");
    replay->add_option("--ecg-lead", r.ecgLead, "the lead to send, by its description (default: the first)");
    replay->add_flag("--quiet", r.quiet, "no status output");
    return {replay, [args] { return runReplay(*args); }};
}

Command addReceiveCommand(CLI::App& cli) {
    auto args = std::make_shared<ReceiveArgs>();
    ReceiveArgs& v = *args;
    auto* receive = cli.add_subcommand("receive", "receive an OpenIGTLink stream headless: status, and a PLUS sequence with --record");
    auto* address = receive->add_option("address", v.address, "igtl://HOST:PORT[/DEVICE] to connect to");
    auto* listen = receive->add_option("--listen", v.listenPort, "listen on this port instead (peers connect)")->check(CLI::Range(0, 65535));
    address->excludes(listen);
    receive->add_option("--record", v.record, "write what arrives as a PLUS sequence (FILE.igs.mha and FILE.igs.raw)");
    receive->add_flag("--overwrite", v.overwrite, "replace an existing recording");
    receive->add_option("--frames", v.frames, "stop after this many images")->check(CLI::Range(1, 100000000));
    receive->add_option("--seconds", v.seconds, "stop after this many seconds")->check(CLI::Range(0.0, 1e7));
    receive->add_flag("--until-closed", v.untilClosed, "stop when the peer closes the connection (no reconnect)");
    receive->add_option("--max-message-mib", v.maxMessageMiB, "largest message accepted, MiB")->check(CLI::Range(0.001, 4096.0))->capture_default_str();
    receive->add_flag("--gpu-latency", v.gpuLatency, "benchmark: upload each newest image into a ring of GPU textures; print latency percentiles");
    receive->add_flag("--quiet", v.quiet, "no status line");
    return {receive, [args] { return runReceive(*args); }};
}

}  // namespace phasecast::app
