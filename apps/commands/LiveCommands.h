// The live subcommands: `phasecast replay` (a sender, as PLUS Server: a PLUS sequence over
// OpenIGTLink) and `phasecast receive` (a headless receiver that shows the stream's status and
// records it as a PLUS sequence). Their setups, addReplayCommand and addReceiveCommand, are
// declared in CommandLine.h.
#pragma once

#include <filesystem>
#include <string>

namespace phasecast::app {

struct ReplayArgs {
    std::filesystem::path source;       // a PLUS sequence (.igs.mha, .seq.mha, .igs.nrrd)
    std::string synthetic;              // instead: a test pattern "WxH" (2D) or "WxHxD" (3D), uint8,
                                        // stamped with this machine's steady clock when sent (benchmarks)
    int port = 18944;                   // --igtl-listen (0: a free port, printed)
    double rate = -1.0;                 // frames per second; 0: as fast as peers take them; < 0: the sequence's own timestamps
    bool loop = false;
    std::filesystem::path calibration;  // PLUS device-set XML or transform file (ImageToProbe)
    std::string world = "Reference";    // the frame the IMAGE poses are in: device "Image_<world>"
    int maxFrames = 0;                  // stop after this many frames (0: the sequence, or for ever with --loop)
    double waitSeconds = 0.0;           // give up when no peer connected within this time (0: wait for ever)
    std::filesystem::path ecg;          // a WFDB record (.hea): its samples go as SENSOR messages "ECG"
    std::string ecgLead;                // the lead to send (its description, e.g. "MLII"); default the first
    bool quiet = false;
};

struct ReceiveArgs {
    std::string address;             // igtl://HOST:PORT[/DEVICE]
    int listenPort = -1;             // --listen PORT instead: peers connect to us
    std::filesystem::path record;    // --record FILE.igs.mha
    bool overwrite = false;
    int frames = 0;                  // stop after this many images (0: no limit)
    double seconds = 0.0;            // stop after this long (0: no limit)
    bool untilClosed = false;        // stop when the peer closes the connection
    double maxMessageMiB = 256.0;
    bool gpuLatency = false;         // upload each newest image to the GPU and time it (benchmark)
    bool quiet = false;
};

int runReplay(const ReplayArgs& args);
int runReceive(const ReceiveArgs& args);

}  // namespace phasecast::app
