// Parsing of command-line values shared by the subcommands and `phasecast batch`: picture sizes
// ("1920x1080") and phase selections ("all", "ed,es", "3", "0-9", "0,5,10-12"). Bad values
// throw UsageError (exit 2).
#pragma once

#include "fusion/Math.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace phasecast::app {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

ivec2 parseSize(const std::string& text);

// End-diastole and end-systole frames (0-based) of the reference sequence, -1 where the scene
// does not say (keyFrames in RenderJob.h).
struct KeyFrames {
    int endDiastole = -1;
    int endSystole = -1;
};

// Frame indices of the reference modality, ascending, each < frameCount. "ed" and "es" name the
// key frames and may stand in a comma list ("ed,es", "ed,5-7"); they are refused when unknown.
std::vector<std::size_t> parsePhases(const std::string& text, std::size_t frameCount, KeyFrames keys = {});

}  // namespace phasecast::app
