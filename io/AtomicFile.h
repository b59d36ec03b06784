// Writing user files safely: to a temporary name beside the target, then renamed over it, so
// that a crash or a full disk never leaves a half-written file; and never replacing an
// existing file unless the caller says so.
#pragma once

#include <filesystem>
#include <functional>

namespace phasecast::io {

enum class Overwrite { No, Yes };

// Calls write(temporaryPath), then renames it to `target`. Throws InputError when the target
// exists and overwrite is No, or when writing fails (the temporary file is removed).
void writeAtomically(const std::filesystem::path& target, Overwrite overwrite,
                     const std::function<void(const std::filesystem::path&)>& write);

}  // namespace phasecast::io
