// The inputs of this command, so that no output replaces one: readers (and commands, for the
// files they open themselves) register every file they read; an output whose target is one of
// them (the same device and inode, or the same path once links are resolved) is refused.
// One registry per process: a command is one process. Thread-safe.
#pragma once

#include <filesystem>
#include <optional>

namespace phasecast::io {

// Remembers `file` as an input of this command. A path that does not exist is ignored.
void registerInput(const std::filesystem::path& file);

// The registered input that `target` would replace, if any.
std::optional<std::filesystem::path> inputAt(const std::filesystem::path& target);

// Forgets one input: the viewer's Save over the scene file it opened (the file was read whole
// and saving it is the user's intent); the data files that scene names stay protected.
void forgetInput(const std::filesystem::path& file);

// Forgets every input (tests).
void forgetInputs();

}  // namespace phasecast::io
