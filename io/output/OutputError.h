// The one error of every writer: an output that could not be written (refused before writing,
// or failed while writing), naming the path and the reason, the operating system's included.
// The command turns it into exit code 5.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace phasecast::io {

class OutputError : public std::runtime_error {
public:
    OutputError(const std::filesystem::path& file, const std::string& reason)
        : std::runtime_error(file.string() + ": " + reason), file_(file), reason_(reason) {}
    const std::filesystem::path& file() const { return file_; }
    const std::string& reason() const { return reason_; }

private:
    std::filesystem::path file_;
    std::string reason_;
};

// "what: the OS message of errorNumber". Pass errno as saved right after the failing call:
// anything called in between (even a path conversion) may change it.
OutputError systemOutputError(const std::filesystem::path& file, const std::string& what, int errorNumber);

}  // namespace phasecast::io
