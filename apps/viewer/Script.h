// Scripted viewer actions, so that tests (and batch jobs) can drive the interface without a
// person: `phasecast view SCENE --script "pause; phase 0.25; opacity 1 0.5; save s.json"`.
// Commands are separated by ';' (or new lines), words by spaces; one command runs per drawn
// frame, in order, through the same actions as the keys and panels. The command list is in
// docs/USER_GUIDE.md ("Scripted actions") and in scriptCommands() (ScriptActions.cpp): one entry
// per command with its syntax, help and handler, which parseScript, the help panel and the keys
// all read. A new action is one entry there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace phasecast::app {

struct ScriptCommand {
    std::string name;
    std::vector<std::string> args;
    std::string text;  // as written, for messages
};

struct ViewerState;
class ScriptRunner;

// One scripted command: its name, how many words may follow it, its help line and what it does.
struct ScriptCommandEntry {
    const char* name;
    int minArgs, maxArgs;
    const char* usage;  // "name ARGS  what it does": the help line, and what a wrong count says
    // runner: the script's (for `wait`, `live-wait`), null when a key runs the command.
    void (*run)(ViewerState& state, const ScriptCommand& c, ScriptRunner* runner);
    bool whileArriving = false;  // runs beside the frames of a progressive open still arriving
};
// Every command, in the order written (ScriptActions.cpp).
const std::vector<ScriptCommandEntry>& scriptCommands();
// The entry named `name`, or null.
const ScriptCommandEntry* findScriptCommand(const std::string& name);
// Runs a command outside a script (a key): as its script line would, without `wait`s.
void runCommand(ViewerState& state, const ScriptCommand& c);

// Throws UsageError (exit 2) for an unknown command or a wrong number of arguments.
std::vector<ScriptCommand> parseScript(const std::string& text);
// One line per command: "name ARGS  what it does", sorted by name.
const std::vector<std::string>& scriptCommandHelp();

// Argument i of a command as a finite number; throws UsageError naming the command.
double scriptNumber(const ScriptCommand& c, std::size_t i);
// The landmark commands (landmarks, pick, target, landmark, undo, redo, fit); false for others.
bool runLandmarkCommand(ViewerState& state, const ScriptCommand& c);
// The measurement commands (measure, unmeasure, markups: ScriptMeasurements.cpp); false for others.
bool runMeasurementCommand(ViewerState& state, const ScriptCommand& c);

class ScriptRunner {
public:
    explicit ScriptRunner(std::vector<ScriptCommand> commands) : commands_(std::move(commands)) {}
    bool done() const { return next_ >= commands_.size() && wait_ == 0 && liveImages_ == 0; }
    // Runs the next command (or counts down a `wait`). A refused file write or a bad argument
    // value throws (io::InputError, UsageError): the viewer prints it and exits with its code.
    void step(ViewerState& state);
    // `wait N`: the next N steps draw frames only.
    void waitFrames(int frames) { wait_ = frames; }
    // `live-wait N [S]`: steps wait until N images came on the first live stream and one since is
    // shown, for at most `seconds`.
    void waitForLive(std::uint64_t images, double seconds);

private:
    std::vector<ScriptCommand> commands_;
    std::size_t next_ = 0;
    int wait_ = 0;
    // A `live-wait`: the images to wait for and the steady-clock deadline (0: none pending).
    std::uint64_t liveImages_ = 0;
    double liveDeadline_ = 0.0;
    long liveShownAtArrival_ = -1;  // frames shown when the Nth image had come
    bool liveWaiting(ViewerState& state);
};

}  // namespace phasecast::app
