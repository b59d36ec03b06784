// The one error type of every reader and writer: the file, the field (header key, JSON path,
// DICOM tag, ...) and what was expected. The command turns it into exit code 3.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace phasecast::io {

class InputError : public std::runtime_error {
public:
    InputError(const std::filesystem::path& file, std::string field, const std::string& message)
        : std::runtime_error(file.string() + ": " + (field.empty() ? "" : field + ": ") + message),
          file_(file), field_(std::move(field)) {}
    const std::filesystem::path& file() const { return file_; }
    const std::string& field() const { return field_; }

private:
    std::filesystem::path file_;
    std::string field_;
};

// Checks a freshly read sequence's invariants (fusion::VolumeSequence::validate) and turns a
// violation into an InputError for `file`, so that no half-consistent sequence leaves a reader.
template <typename Sequence>
void validateRead(const Sequence& sequence, const std::filesystem::path& file, const std::string& field = "geometry") {
    try {
        sequence.validate();
    } catch (const std::invalid_argument& e) {
        throw InputError(file, field, e.what());
    }
}

// Largest image a reader accepts before allocating (all frames together). Beyond it the file is
// refused as absurd rather than exhausting memory.
constexpr std::uint64_t MaxImageBytes = 16ull << 30;

}  // namespace phasecast::io
