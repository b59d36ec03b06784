// `phasecast-gpu live`: the live benchmark of issue 21 in the lean binary. A sender thread
// broadcasts uint8 test frames over OpenIGTLink on 127.0.0.1 (io/igtl/IgtlBroadcaster, as
// `phasecast replay --synthetic` does), each stamped with the steady clock as it is packed; the
// receiver (io/igtl/IgtlReceiver) feeds a display loop that takes the newest frame, uploads it
// through render::LiveTextureRing and, once the upload is on the GPU, draws it into an offscreen
// picture (render::LivePresenter) and waits on the draw's fence: "presented". Method and
// predictions: docs/PERFORMANCE.md, "Live input".
#pragma once

#include "fusion/Math.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace phasecast::bench {

struct LiveCase {
    ivec3 dims{820, 616, 1};  // z > 1: a volume
    double rateHz = 60.0;
    double seconds = 10.0;
};

struct LatencyStats {
    std::size_t count = 0;
    double p50Ms = 0.0, p99Ms = 0.0, maxMs = 0.0;
    static LatencyStats of(std::vector<double> seconds);
    nlohmann::json toJson() const;
};

struct LiveCaseResult {
    LiveCase c;
    std::uint64_t sent = 0;       // images the sender sent
    std::uint64_t received = 0;   // images the receiver decoded for the display
    std::uint64_t presented = 0;  // images drawn and fenced
    // A newer image replaced it before it was drawn (taken together on arrival, or overtaken
    // while its upload was in flight): what a display is meant to do.
    std::uint64_t skipped = 0;
    // Lost because the display was behind: its ring overflowed, or no texture was free.
    std::uint64_t dropped = 0;
    LatencyStats fromReceipt, fromStamp;  // -> presented
    double presentedHz = 0.0;             // presented per second of sending
    nlohmann::json toJson() const;
    std::string line() const;  // one line of the report
};

// Runs one case with its own sender thread and receiver on a free port of 127.0.0.1; needs a
// current GL 4.5 context. Throws std::runtime_error when no connection comes within 10 s.
LiveCaseResult runLiveCase(const LiveCase& c);

// The cases of issue 21: 820x616 at 30, 60 and 120 Hz, and a 128^3 volume at 20 Hz.
std::vector<LiveCase> liveCases(double seconds);

}  // namespace phasecast::bench
