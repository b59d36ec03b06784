// Helpers shared by the libFuzzer targets: the input as text, or written to a scratch file
// (one per process) for readers that take a path. Only InputError is an expected outcome;
// anything else escaping a target is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

namespace phasecast::fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

inline std::filesystem::path scratchFile(const std::string& name, const std::uint8_t* data, std::size_t size) {
    const auto dir = std::filesystem::temp_directory_path() / ("phasecast-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto file = dir / name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return file;
}

}  // namespace phasecast::fuzz
