#include "viewer/LiveStreams.h"

#include "viewer/LiveRecorder.h"
#include "viewer/ViewerState.h"

#include "fusion/PlaneTexels.h"
#include "io/igtl/TrackedFrameAssembler.h"

#include "Options.h"

#include <cstdio>
#include <iterator>

namespace phasecast::app {

namespace {

constexpr std::size_t DisplayRing = 4;     // the newest image or two: older ones are never drawn
constexpr std::size_t EventRing = 16384;   // ECG samples (a few hundred a second) and the rest
constexpr std::size_t TextureSlots = 3;
constexpr const char* TriggerDevice = "Trigger";  // a STRING or STATUS of this name: an R-wave trigger

void connectStream(LiveStream& l, LiveRecorder* recorder) {
    if (l.images) l.skippedBefore += l.images->dropped();  // the ring of the connection before
    l.receiver = io::IgtlReceiver::connect(l.address.host, l.address.port);
    l.images = l.receiver->subscribe(DisplayRing, l.address.device, io::IgtlReceiver::Kinds::Images);
    // ECG and triggers come under their own device names, not the image's.
    l.events = l.receiver->subscribe(EventRing, {}, io::IgtlReceiver::Kinds::NotImages);
    if (recorder) recorder->follow(l.receiver.get(), l.address.device);
}

// The frame as the plane's images: one 2D frame in PLUS's Image frame (pixel column and row,
// spacing 1), its pose the IMAGE matrix (index -> the device's frame, e.g. Reference).
LiveStream::Frame frameOf(const io::LiveMessage& m, const io::LiveImage& image) {
    auto seq = std::make_shared<fusion::VolumeSequence>();
    seq->geometry.dims = image.dims;
    seq->scalarType = image.scalarType;
    seq->components = image.components;
    seq->frames = {image.pixels};
    seq->framePhases = {0.0};
    LiveStream::Frame f;
    f.worldFromImage = image.frameFromIndex * glm::inverse(seq->geometry.worldFromIndex());
    f.images = std::move(seq);
    f.timestamp = m.timestampSeconds;
    f.received = m.receivedSeconds;
    return f;
}

// The ECG's R peaks and trigger messages into the clock's live beats.
void takeEvents(ViewerState& s, LiveStream& l) {
    for (const io::LiveMessage& m : l.events->takeAll()) {
        for (double peak : l.ecg.add(m)) s.clock.addRPeak(peak);
        if (m.device == TriggerDevice && (m.type == "STRING" || m.type == "STATUS")) s.clock.addTrigger(m.timestampSeconds);
    }
}

// The newest image, uploaded into the ring; false when none came (or it cannot be shown).
void takeNewestImage(ViewerState& s, LiveStream& l) {
    std::optional<io::LiveMessage> m = l.images->takeNewest();
    // Older images the display ring let go: skipped for a newer one, or pushed out while full.
    l.framesSkipped = l.skippedBefore + l.images->dropped();
    if (!m) return;
    const auto* image = std::get_if<io::LiveImage>(&m->content);
    if (!image || !image->pixels) return;
    if (image->dims.z != 1) {  // a live volume is not drawn yet (its frames are recorded)
        ++l.volumesSkipped;
        return;
    }
    LiveStream::Frame f = frameOf(*m, *image);
    const fusion::PlaneLayer& layer = s.scene.planes[l.plane];
    const fusion::PlaneTexels texels = fusion::planeTexels(*f.images, 0, layer.sector, layer.fan);
    const ivec2 size{texels.width, texels.height};
    if (!l.ring || l.ring->dims() != ivec3(size, 1) || (l.ring->scalarType() == fusion::ScalarType::UInt8) != texels.colour) {
        l.ring.reset();
        l.ring.emplace(render::LiveTextureRing::planeTexels(size, texels.colour, TextureSlots));
        l.uploading.clear();
    }
    const void* data = texels.colour ? static_cast<const void*>(texels.rgba.data()) : texels.valueMask.data();
    const std::uint64_t tag = l.nextTag++;
    if (!l.ring->upload(data, tag)) {
        ++l.ringDropped;
        return;
    }
    l.uploading[tag] = std::move(f);
}

// What the ring shows now becomes the plane's images and pose, and the MR's phase.
void showNewest(ViewerState& s, LiveStream& l, std::vector<render::GpuScene::LivePlane>& live) {
    if (!l.ring) return;
    const std::optional<render::LiveTextureRing::Ready> ready = l.ring->newest();
    if (!ready) return;
    if (const auto it = l.uploading.find(ready->tag); it != l.uploading.end()) {
        l.shown = std::move(it->second);
        l.uploading.erase(l.uploading.begin(), std::next(it));  // older uploads will never be shown
        l.newlyShown = true;
        ++l.framesShown;
        l.shownAt.push_back(io::liveClockSeconds());
    }
    if (!l.shown) return;
    fusion::PlaneLayer& layer = s.scene.planes[l.plane];
    layer.images = l.shown->images;
    layer.worldFromImage = {l.shown->worldFromImage};
    live.push_back({layer.images.get(), ready->texture});
    l.shownPhase = s.clock.phaseAt(l.shown->timestamp);
}

double shownRate(const LiveStream& l) {
    const double now = io::liveClockSeconds();
    while (!l.shownAt.empty() && now - l.shownAt.front() > 2.0) l.shownAt.pop_front();
    if (l.shownAt.size() < 2) return 0.0;
    return double(l.shownAt.size() - 1) / std::max(now - l.shownAt.front(), 1e-3);
}

}  // namespace

LiveSession::~LiveSession() = default;

void startLiveStreams(ViewerState& s) {
    if (s.gpu) s.gpu->setLivePlanes({});  // the textures go with the session
    s.live.reset();
    auto session = std::make_shared<LiveSession>();
    for (std::size_t i = 0; i < s.scene.planes.size(); ++i) {
        const std::string& source = s.scene.planes[i].source;
        if (!io::isIgtlSource(source)) continue;
        LiveStream l;
        l.plane = i;
        l.address = io::parseIgtlAddress(source, s.scenePath, "/modalities: " + s.scene.planes[i].name);
        session->streams.push_back(std::move(l));
    }
    if (!s.options.record.empty()) {
        if (session->streams.empty()) throw UsageError("view: --record: the scene has no live (igtl://) modality to record");
        session->recorder = std::make_unique<LiveRecorder>(s.options.record, s.options.overwriteRecord ? io::Overwrite::Yes : io::Overwrite::No);
    }
    for (std::size_t i = 0; i < session->streams.size(); ++i)
        connectStream(session->streams[i], i == 0 ? session->recorder.get() : nullptr);  // one sequence: the first stream's
    if (!session->streams.empty()) s.live = std::move(session);
}

void setLiveConnected(ViewerState& s, std::size_t stream, bool connected) {
    if (!s.live || stream >= s.live->streams.size()) return;
    LiveStream& l = s.live->streams[stream];
    if (connected == bool(l.receiver)) return;
    LiveRecorder* recorder = stream == 0 ? s.live->recorder.get() : nullptr;
    if (connected) return connectStream(l, recorder);
    if (recorder) recorder->follow(nullptr, {});
    l.receiver.reset();  // closes the connection; the last frame stays shown
}

void updateLiveStreams(ViewerState& s) {
    if (!s.live) return;
    std::vector<render::GpuScene::LivePlane> live;
    const LiveStream* phaseFrom = nullptr;
    for (LiveStream& l : s.live->streams) {
        if (l.receiver) {
            takeEvents(s, l);
            takeNewestImage(s, l);
        }
        showNewest(s, l, live);
        if (l.shown && l.receiver && !phaseFrom) phaseFrom = &l;
    }
    s.gpu->setLivePlanes(std::move(live));
    // Every live frame shows the MR at its own phase: the first connected stream's frame sets it.
    if (phaseFrom) s.clock.scrub(phaseFrom->shownPhase);
}

void liveFramePresented(ViewerState& s) {
    if (!s.live) return;
    const double now = io::liveClockSeconds();
    for (LiveStream& l : s.live->streams) {
        if (!l.newlyShown || !l.shown) continue;
        l.newlyShown = false;
        l.latencyMs = (now - l.shown->received) * 1000.0;
        l.latencyMaxMs = std::max(l.latencyMaxMs, l.latencyMs);
        l.latencySumMs += l.latencyMs;
        ++l.latencySamples;
    }
}

const LiveStream* liveStreamOf(const ViewerState& s, std::size_t plane) {
    if (!s.live) return nullptr;
    for (const LiveStream& l : s.live->streams)
        if (l.plane == plane) return &l;
    return nullptr;
}

std::string describeLiveStream(const ViewerState& s, const LiveStream& l) {
    std::string text;
    if (!l.receiver) {
        text = "disconnected (by you)";
    } else {
        const io::LiveStreamStatus st = l.receiver->status();
        text = st.connected ? "connected" : st.connections == 0 ? "connecting" : "disconnected, reconnecting";
        if (st.connections > 1) text += ", " + std::to_string(st.connections - 1) + " reconnects";
        if (!st.lastProblem.empty()) text += ", last fault: " + st.lastProblem;
    }
    char line[400];
    std::snprintf(line, sizeof line, ", %.1f fps shown, %llu shown, latency %.1f ms (mean %.1f, max %.1f), %llu dropped (%llu not shown: newer came first, %llu ring full)",
                  shownRate(l), (unsigned long long)l.framesShown, l.latencyMs, l.latencySamples ? l.latencySumMs / double(l.latencySamples) : 0.0,
                  l.latencyMaxMs, (unsigned long long)(l.framesSkipped + l.ringDropped), (unsigned long long)l.framesSkipped,
                  (unsigned long long)l.ringDropped);
    text += line;
    if (l.shown) {
        std::snprintf(line, sizeof line, ", frame t %.6f s phase %.4f", l.shown->timestamp, l.shownPhase);
        text += line;
    }
    if (l.volumesSkipped) text += ", " + std::to_string(l.volumesSkipped) + " 3D images not shown";
    text += l.ecg.describe();
    if (s.clock.triggerCount() > 0) text += ", " + std::to_string(s.clock.triggerCount()) + " triggers";
    if (s.live && l.plane == s.live->streams.front().plane && s.live->recorder) text += "; " + s.live->recorder->describe();
    return text;
}

}  // namespace phasecast::app
