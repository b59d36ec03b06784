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

// The syntax of a --phases list alone, for a list read before its data (a cohort manifest):
// whether its frames exist is parsePhases's to say, against the data's frame count.
void checkPhasesSyntax(const std::string& text);
// Frame indices of the reference modality, ascending, each < frameCount. "ed" and "es" name the
// key frames and may stand in a comma list ("ed,es", "ed,5-7"); they are refused when unknown.
std::vector<std::size_t> parsePhases(const std::string& text, std::size_t frameCount, KeyFrames keys = {});

// Syntax of layout and view names (a manifest or command line that names an unknown one is bad
// input): throws UsageError naming the value.
void checkLayoutNames(const std::string& layout, const std::vector<std::string>& views);

}  // namespace phasecast::app
