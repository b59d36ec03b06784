// Undo and redo of the viewer's landmark edits (add, delete, move, toggle target, clear): each
// edit keeps the pairs as they were before it, so that undo puts them back and redo replays
// it. Whole snapshots, since a session holds tens of pairs, not thousands.
#pragma once

#include "fusion/Math.h"

#include <cstddef>
#include <string>
#include <vector>

namespace phasecast::app {

struct LandmarkPair {
    double phase = 0.0;
    dvec3 reference{0.0};  // reference world, mm
    dvec3 modality{0.0};   // the modality's own world, mm
    bool target = false;   // held out: counts for the TRE, not in the fit
    bool operator==(const LandmarkPair&) const = default;
};

class LandmarkHistory {
public:
    // An edit called `what` turned `before` into the pairs there are now. Forgets what could be
    // redone; keeps the last Limit edits.
    void record(std::vector<LandmarkPair> before, std::string what);
    // Puts `pairs` back as they were before the last edit (undo) or after the last undone one
    // (redo); false, leaving them alone, when there is nothing to undo / redo.
    bool undo(std::vector<LandmarkPair>& pairs);
    bool redo(std::vector<LandmarkPair>& pairs);
    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    // What undo / redo would do ("move pair 2"); empty when nothing.
    std::string undoName() const { return undo_.empty() ? std::string() : undo_.back().what; }
    std::string redoName() const { return redo_.empty() ? std::string() : redo_.back().what; }
    void clear();

    static constexpr std::size_t Limit = 256;

private:
    struct Step {
        std::vector<LandmarkPair> pairs;  // the other side of the edit
        std::string what;
    };
    std::vector<Step> undo_, redo_;
};

}  // namespace phasecast::app
