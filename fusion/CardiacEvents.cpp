#include "fusion/CardiacEvents.h"

#include "fusion/PhaseMapping.h"

#include <algorithm>

namespace phasecast::fusion {

const char* cardiacEventTag(CardiacEvent event) {
    switch (event) {
    case CardiacEvent::EndDiastole: return "ED";
    case CardiacEvent::EndSystole: return "ES";
    case CardiacEvent::None: break;
    }
    return "";
}

const char* eventSourceName(EventSource source) {
    switch (source) {
    case EventSource::User: return "set in the scene";  // marked in the viewer, or a scene file's playback
    case EventSource::Data: return "from the data";
    case EventSource::Gating: return "ECG gating (the frame nearest the R wave)";
    case EventSource::None: break;
    }
    return "unknown";
}

namespace {
// The first modality whose data names the frame (volumes first, then planes).
std::optional<double> phaseFromData(const Scene& scene, int VolumeSequence::*frame) {
    const auto of = [&](const std::shared_ptr<const VolumeSequence>& s) -> std::optional<double> {
        if (!s) return std::nullopt;
        const int k = (*s).*frame;
        if (k < 0 || std::size_t(k) >= s->framePhases.size()) return std::nullopt;
        return s->framePhases[std::size_t(k)];
    };
    for (const VolumeLayer& v : scene.volumes)
        if (auto p = of(v.sequence)) return p;
    for (const PlaneLayer& p : scene.planes)
        if (auto q = of(p.images)) return q;
    return std::nullopt;
}
}  // namespace

CardiacEventPhases cardiacEventPhases(const Scene& scene) {
    CardiacEventPhases out;
    const Playback& pb = scene.playback;
    if (pb.endDiastolePhase) out.endDiastole = *pb.endDiastolePhase, out.endDiastoleSource = EventSource::User;
    else if (auto p = phaseFromData(scene, &VolumeSequence::endDiastoleFrame)) out.endDiastole = p, out.endDiastoleSource = EventSource::Data;
    if (pb.endSystolePhase) out.endSystole = *pb.endSystolePhase, out.endSystoleSource = EventSource::User;
    else if (auto p = phaseFromData(scene, &VolumeSequence::endSystoleFrame)) out.endSystole = p, out.endSystoleSource = EventSource::Data;
    const VolumeSequence* reference = scene.referenceSequence();
    // Trigger delays are phases after the R wave (end-diastole): the frame nearest it, either
    // side (a frame at 0.97 is 0.03 before the next R, nearer than one at 0.05 after this one).
    if (!out.endDiastole && reference && reference->phaseSource == PhaseSource::TriggerTime && !reference->framePhases.empty()) {
        out.endDiastole = reference->framePhases[nearestFrame(reference->framePhases, 0.0)];
        out.endDiastoleSource = EventSource::Gating;
    }
    return out;
}

CardiacEvent cardiacEventAt(const Scene& scene, double phase) {
    const VolumeSequence* reference = scene.referenceSequence();
    if (!reference || reference->framePhases.empty()) return CardiacEvent::None;
    const CardiacEventPhases events = cardiacEventPhases(scene);
    const std::size_t shown = nearestFrame(reference->framePhases, phase);
    if (events.endDiastole && nearestFrame(reference->framePhases, *events.endDiastole) == shown) return CardiacEvent::EndDiastole;
    if (events.endSystole && nearestFrame(reference->framePhases, *events.endSystole) == shown) return CardiacEvent::EndSystole;
    return CardiacEvent::None;
}

}  // namespace phasecast::fusion
