#include "viewer/LandmarkHistory.h"

#include <utility>

namespace phasecast::app {

void LandmarkHistory::record(std::vector<LandmarkPair> before, std::string what) {
    undo_.push_back({std::move(before), std::move(what)});
    if (undo_.size() > Limit) undo_.erase(undo_.begin());
    redo_.clear();
}

bool LandmarkHistory::undo(std::vector<LandmarkPair>& pairs) {
    if (undo_.empty()) return false;
    Step step = std::move(undo_.back());
    undo_.pop_back();
    std::swap(step.pairs, pairs);  // the step now holds the pairs after the edit
    redo_.push_back(std::move(step));
    return true;
}

bool LandmarkHistory::redo(std::vector<LandmarkPair>& pairs) {
    if (redo_.empty()) return false;
    Step step = std::move(redo_.back());
    redo_.pop_back();
    std::swap(step.pairs, pairs);
    undo_.push_back(std::move(step));
    return true;
}

void LandmarkHistory::clear() {
    undo_.clear();
    redo_.clear();
}

}  // namespace phasecast::app
