// Progress of a long operation (loading, exporting): fraction done in [0,1] and a short label.
#pragma once

#include <functional>
#include <string_view>

namespace phasecast::io {

using Progress = std::function<void(double fraction, std::string_view what)>;

}  // namespace phasecast::io
