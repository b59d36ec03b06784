// The viewer's live modalities: a plane whose scene "source" is "igtl://HOST:PORT/DEVICE"
// (docs/SCENE_FORMAT.md). The viewer owns one receiver per live plane (io/igtl/IgtlReceiver.h:
// a producer thread that connects and reconnects with back-off); each display frame takes the
// newest frame that has come (never waiting on the network), uploads its texels through a
// render::LiveTextureRing and draws it at the pose its IMAGE matrix gives (PLUS's
// "Image_Reference": the image in the Reference frame; the plane's registration maps Reference
// to the MR). The MR is shown at that frame's own phase: PhaseClock::phaseAt(its timestamp),
// from the R peaks of a SENSOR "ECG" stream (io/igtl/LiveEcg.h, the QRS detector) or from the
// scene's heart rate without one. `view --record` writes what arrived as a PLUS sequence on a
// thread of its own (LiveRecorder), so that recording never depends on the display's rate.
#pragma once

#include "fusion/Math.h"
#include "fusion/VolumeSequence.h"
#include "io/igtl/IgtlAddress.h"
#include "io/igtl/IgtlReceiver.h"
#include "io/igtl/LiveEcg.h"
#include "render/LiveTextureRing.h"

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phasecast::app {

struct ViewerState;
class LiveRecorder;

struct LiveStream {
    std::size_t plane = 0;  // scene.planes index
    io::IgtlAddress address;
    std::unique_ptr<io::IgtlReceiver> receiver;  // null while disconnected by the user
    std::shared_ptr<io::LiveMessageRing> images, events;  // newest images; ECG samples and the rest
    io::LiveEcg ecg;
    std::optional<render::LiveTextureRing> ring;

    // A frame as drawn: its host copy (the plane's images), pose and times.
    struct Frame {
        std::shared_ptr<const fusion::VolumeSequence> images;
        dmat4 worldFromImage{1.0};
        double timestamp = 0.0, received = 0.0;
    };
    std::map<std::uint64_t, Frame> uploading;  // by ring tag, until the ring shows it
    std::uint64_t nextTag = 1;
    std::optional<Frame> shown;
    double shownPhase = 0.0;  // phaseAt(shown->timestamp)
    bool newlyShown = false;  // shown first in the frame being drawn: its latency is measured once presented

    std::uint64_t framesShown = 0, framesSkipped = 0, volumesSkipped = 0, ringDropped = 0;
    std::uint64_t skippedBefore = 0;  // framesSkipped by the display rings of earlier connections
    // Steady-clock seconds of the frames shown in the last two seconds (older ones are forgotten
    // as the rate is read: mutable, the status being a const view).
    mutable std::deque<double> shownAt;
    double latencyMs = 0.0, latencyMaxMs = 0.0;  // receipt to presented: the last and the worst
    std::uint64_t latencySamples = 0;
    double latencySumMs = 0.0;
};

struct LiveSession {
    std::vector<LiveStream> streams;
    std::unique_ptr<LiveRecorder> recorder;
    ~LiveSession();
};

// Starts a receiver for every igtl:// plane of s.scene, and the recorder when s.options asks;
// called once a scene is adopted (an earlier session is stopped first).
void startLiveStreams(ViewerState& s);
// The Modalities panel's connect / disconnect of stream i.
void setLiveConnected(ViewerState& s, std::size_t stream, bool connected);
// Once per display frame, before GpuScene::sync: the newest frame of each stream becomes its
// plane's images and pose, its texels go up the ring, and the clock shows its phase.
void updateLiveStreams(ViewerState& s);
// After the frame is presented (swap): the latency of the frames shown first in it.
void liveFramePresented(ViewerState& s);
// The live plane's stream, or null.
const LiveStream* liveStreamOf(const ViewerState& s, std::size_t plane);
// "connected, 29.8 fps shown, latency 4.1 ms (max 9.0), 0 dropped, frame t 12.345 s phase 0.431, ..."
std::string describeLiveStream(const ViewerState& s, const LiveStream& l);

}  // namespace phasecast::app
