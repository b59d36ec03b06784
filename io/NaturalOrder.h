// Natural ordering of file names, as a person numbers frames: "frame2.png" before "frame10.png".
// Runs of digits compare by value, everything else case-insensitively.
#pragma once

#include <string_view>

namespace phasecast::io {

bool naturalLess(std::string_view a, std::string_view b);

}  // namespace phasecast::io
