#include "io/scene/ScenePlaneCalibration.h"

#include "fusion/CardiacEvents.h"

#include <cmath>

namespace phasecast::io {

void readPlaneCalibration(JsonObject& o, fusion::PlaneCalibration& c) {
    if (o.has("mmPerPixel")) c.mmPerPixel = o.numberIn("mmPerPixel", 0.0, 0.0, 1000.0, true);
    if (!o.has("rPeakFrames")) {
        if (o.has("beat")) o.fail("beat", "a beat is chosen among marked R peaks: give \"rPeakFrames\"");
        return;
    }
    if (o.has("framePhases")) o.fail("rPeakFrames", "expected \"framePhases\" or \"rPeakFrames\", not both");
    const std::vector<double> frames = o.numbers("rPeakFrames");
    if (frames.empty()) o.fail("rPeakFrames", "expected at least one R-peak frame (0-based frame numbers)");
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const std::string p = childPointer(o.pointer("rPeakFrames"), i);
        if (!(frames[i] >= 0.0 && frames[i] < 1e9 && frames[i] == std::floor(frames[i])))
            failAt(o.file(), p, "expected a frame number (an integer from 0)");
        if (i > 0 && !(frames[i] > frames[i - 1])) failAt(o.file(), p, "expected R-peak frames in ascending order");
        c.rPeakFrames.push_back(int(frames[i]));
    }
    c.beat = int(o.integer("beat", 0, 0, 1000000));
}

void writePlaneCalibration(OrderedJson& o, const fusion::PlaneCalibration& c) {
    if (c.mmPerPixel > 0.0) o["mmPerPixel"] = c.mmPerPixel;
    if (!c.rPeakFrames.empty()) {
        o["rPeakFrames"] = c.rPeakFrames;
        o["beat"] = c.beat;
    }
}

std::optional<fusion::EchoView> readEchoView(JsonObject& o) {
    if (!o.has("echoView")) return std::nullopt;
    std::vector<std::string> names;
    for (fusion::EchoView v : fusion::kEchoViews) names.push_back(fusion::echoViewName(v));
    return fusion::parseEchoView(o.choice("echoView", "acquired", names));
}

double rPeakTargetPhase(const fusion::Scene& scene) {
    fusion::Scene volumes;
    volumes.volumes = scene.volumes;
    volumes.playback = scene.playback;
    return fusion::cardiacEventPhases(volumes).endDiastole.value_or(0.0);
}

}  // namespace phasecast::io
