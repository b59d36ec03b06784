// End-diastole and end-systole of a scene: where they come from (the user, the data: ACDC
// Info.cfg frames, ECG-gated timing) and whether the picture at a phase shows one of them.
// The tag in annotations and the marks on the viewer's timeline read these.
#pragma once

#include "fusion/Scene.h"

#include <optional>

namespace phasecast::fusion {

enum class CardiacEvent { None, EndDiastole, EndSystole };
const char* cardiacEventTag(CardiacEvent event);  // "ED", "ES", ""

enum class EventSource { None, User, Data, Gating };
const char* eventSourceName(EventSource source);

struct CardiacEventPhases {
    std::optional<double> endDiastole, endSystole;  // cardiac phases in [0,1)
    EventSource endDiastoleSource = EventSource::None, endSystoleSource = EventSource::None;
};

// Per event, the first of: the phase the scene sets (Playback: the user's, or an export's), the
// frame the data names (the first modality with ED/ES frames, e.g. ACDC Info.cfg), and for ED
// only, ECG-gated timing of the reference modality (trigger times: the frame at the R-wave
// trigger, the phase nearest 0 either side, is by the definition of gating end-diastole).
CardiacEventPhases cardiacEventPhases(const Scene& scene);

// The event the picture at `phase` shows: the reference modality's frame shown there is the
// one nearest the event's phase.
CardiacEvent cardiacEventAt(const Scene& scene, double phase);

}  // namespace phasecast::fusion
