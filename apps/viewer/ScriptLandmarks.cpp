// The scripted landmark commands (their syntax is in the command table, ScriptActions.cpp): choosing the modality,
// placing points by pixel in any view, editing pairs, undo and redo, and the fit.
#include "viewer/Modality.h"
#include "viewer/Script.h"
#include "viewer/ViewerState.h"

#include "Options.h"

#include <cmath>
#include <cstdio>

namespace phasecast::app {

namespace {

[[noreturn]] void refuse(const ScriptCommand& c, const std::string& why) {
    throw UsageError("--script: '" + c.text + "': " + why);
}

// Pair K of a command (1-based, as the table and the markers number them) as an index.
std::size_t pairIndex(const ViewerState& s, const ScriptCommand& c, std::size_t arg) {
    const double k = scriptNumber(c, arg);
    if (!(k >= 1 && k <= double(s.landmarks.pairs.size()) && k == std::floor(k)))
        refuse(c, "no landmark pair " + c.args[arg] + " (there are " + std::to_string(s.landmarks.pairs.size()) + ")");
    return std::size_t(k) - 1;
}

bool refOrMod(const ScriptCommand& c, std::size_t arg) {
    if (c.args.at(arg) != "ref" && c.args[arg] != "mod") refuse(c, "expected ref or mod");
    return c.args[arg] == "ref";
}

void editPair(ViewerState& s, const ScriptCommand& c) {
    const std::string& what = c.args[0];
    const std::size_t i = pairIndex(s, c, 1);
    if (what == "delete" && c.args.size() == 2) s.landmarks.erasePair(i);
    else if (what == "target" && c.args.size() == 3) {
        if (c.args[2] != "on" && c.args[2] != "off") refuse(c, "expected on or off");
        s.landmarks.setTarget(i, c.args[2] == "on");
    } else if (what == "move" && c.args.size() == 6)
        s.landmarks.movePoint(i, refOrMod(c, 2), {scriptNumber(c, 3), scriptNumber(c, 4), scriptNumber(c, 5)});
    else refuse(c, "expected delete K, target K on|off or move K ref|mod X Y Z");
}

}  // namespace

bool runLandmarkCommand(ViewerState& s, const ScriptCommand& c) {
    const std::string& n = c.name;
    Landmarking& l = s.landmarks;
    if (n == "landmarks") {
        const auto m = findModality(s.scene, c.args[0]);
        if (!m || *m == 0) refuse(c, "expected a modality other than the reference (1-" + std::to_string(modalityCount(s.scene) - 1) + " or a name)");
        selectLandmarkModality(l, s.scene, *m);
    } else if (n == "pick") {
        const bool reference = refOrMod(c, 0);
        // Pixels of the capture (the views at window size), so that scripts can pick what they see there.
        placeViewsAsCaptured(s);
        if (!pickLandmark(s, reference, {scriptNumber(c, 1), scriptNumber(c, 2)}, s.framebufferSize())) refuse(c, s.status.text);
    } else if (n == "target") {
        if (l.pairs.empty()) refuse(c, "no landmark pair yet");
        l.setTarget(l.pairs.size() - 1, true);
    } else if (n == "landmark") {
        editPair(s, c);
    } else if (n == "landmark-file") {
        loadLandmarkFile(s, c.args[0], c.args.size() > 1 ? std::filesystem::path(c.args[1]) : std::filesystem::path());
    } else if (n == "undo" || n == "redo") {
        if (!(n == "undo" ? l.history.canUndo() : l.history.canRedo())) refuse(c, "no landmark edit to " + n);
        undoLandmarkEdit(s, n == "redo");
    } else if (n == "fit") {
        const bool acceptPoor = !c.args.empty();
        if (acceptPoor && c.args[0] != "accept-poor") refuse(c, "expected accept-poor");
        if (!l.fit()) refuse(c, l.message);
        // A poor fit is said and left unapplied unless the script accepts it, as the panel asks.
        if (l.poorFit() && !acceptPoor) {
            s.report("landmark fit: " + l.fitSummary() + ": not applied (fit accept-poor applies it)", true);
            return true;
        }
        *fieldsOf(s.scene, l.modality).registration = *l.fitted;
        s.report("landmark fit: " + l.fitSummary() + (l.poorFit() ? ": applied as accepted" : ""), l.poorFit());
    } else {
        return false;
    }
    return true;
}

}  // namespace phasecast::app
