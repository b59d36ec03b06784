// The script commands of interactive adjustment (Adjustment.h): `drag`, `fan`, `scale`, `rpeak`
// and `beat` (their syntax is in the command table, ScriptActions.cpp, and docs/USER_GUIDE.md).
#include "viewer/Adjustment.h"

#include "viewer/Modality.h"
#include "viewer/Script.h"
#include "viewer/ViewerState.h"

#include "Options.h"

#include <cmath>

namespace phasecast::app {

namespace {
double number(const ScriptCommand& c, std::size_t i) { return scriptNumber(c, i); }

int whole(const ScriptCommand& c, std::size_t i) {
    const double v = number(c, i);
    if (v != std::floor(v) || v < 0 || v > 1e9) throw UsageError("--script: '" + c.text + "': expected a whole number, got '" + c.args[i] + "'");
    return int(v);
}

std::size_t modality(const ViewerState& s, const ScriptCommand& c) {
    const auto m = findModality(s.scene, c.args.at(0));
    if (!m) throw UsageError("--script: '" + c.text + "': no modality '" + c.args[0] + "'");
    return *m;
}

// `--script` errors name the command; the actions' own messages follow.
template <typename F> void named(const ScriptCommand& c, F&& action) {
    try {
        action();
    } catch (const UsageError& e) {
        throw UsageError("--script: '" + c.text + "': " + e.what());
    }
}
}  // namespace

bool runAdjustmentCommand(ViewerState& s, const ScriptCommand& c) {
    const std::string& n = c.name;
    if (n == "drag") {
        bool rotate = false, all = s.nudgeAllPhases;
        for (std::size_t i = 5; i < c.args.size(); ++i) {
            const std::string& a = c.args[i];
            if (a == "move" || a == "rotate") rotate = a == "rotate";
            else if (a == "all" || a == "phase") all = a == "all";
            else throw UsageError("--script: '" + c.text + "': expected move, rotate, all or phase, got '" + a + "'");
        }
        const std::size_t m = modality(s, c);
        placeViewsAsCaptured(s);  // pixels of the capture, as `click`
        named(c, [&] { dragModality(s, m, {number(c, 1), number(c, 2)}, {number(c, 3), number(c, 4)}, rotate, all); });
    } else if (n == "fan") {
        std::optional<fusion::FanHandle> handle;
        for (int h = 0; h < fusion::FanHandleCount; ++h)
            if (c.args[1] == fusion::fanHandleName(fusion::FanHandle(h))) handle = fusion::FanHandle(h);
        if (!handle) throw UsageError("--script: '" + c.text + "': expected apex, left, right, near or far");
        const std::size_t m = modality(s, c);
        placeViewsAsCaptured(s);
        named(c, [&] { moveFanHandle(s, m, *handle, {number(c, 2), number(c, 3)}); });
    } else if (n == "scale") {
        const std::size_t m = modality(s, c);
        if (c.args[1] == "clear") named(c, [&] { setPixelSize(s, m, 0.0); });
        else if (c.args.size() != 3) throw UsageError("--script: '" + c.text + "': expected mm-per-px X, depth X or clear");
        else if (c.args[1] != "mm-per-px" && c.args[1] != "depth")
            throw UsageError("--script: '" + c.text + "': expected mm-per-px X, depth X or clear");
        else if (!(number(c, 2) > 0.0)) throw UsageError("--script: '" + c.text + "': expected a size above 0 mm");
        else if (c.args[1] == "mm-per-px") named(c, [&] { setPixelSize(s, m, number(c, 2)); });
        else {
            const ModalityRef ref = modalityAt(s.scene, m);
            if (!ref.plane) throw UsageError("--script: '" + c.text + "': not an ultrasound plane");
            const int rows = s.scene.planes[ref.index].images->geometry.dims.y;
            named(c, [&] { setPixelSize(s, m, number(c, 2) / rows); });
        }
    } else if (n == "rpeak") {
        const std::size_t m = modality(s, c);
        if (c.args.size() == 1) named(c, [&] { markRPeak(s, m, std::nullopt); });
        else if (c.args[1] == "clear") named(c, [&] { clearRPeaks(s, m); });
        else named(c, [&] { markRPeak(s, m, whole(c, 1)); });
    } else if (n == "echo-view") {
        const std::size_t m = modality(s, c);
        const auto view = fusion::parseEchoView(c.args[1]);
        if (!view) throw UsageError("--script: '" + c.text + "': expected acquired, psax, plax, a4c or a2c");
        named(c, [&] { setEchoView(s, m, *view); });
    } else if (n == "beat") {
        const std::size_t m = modality(s, c);
        named(c, [&] { chooseBeat(s, m, whole(c, 1)); });
    } else {
        return false;
    }
    return true;
}

}  // namespace phasecast::app
