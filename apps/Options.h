// Parsing of command-line values shared by the subcommands: picture sizes ("1920x1080") and
// phase selections ("all", "3", "0-9", "0,5,10-12"). Bad values throw UsageError (exit 2).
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
// Frame indices of the reference modality, ascending, each < frameCount.
std::vector<std::size_t> parsePhases(const std::string& text, std::size_t frameCount);

}  // namespace phasecast::app
