// Temporary outputs that must not outlive the process: every temporary file (or folder of
// frames) an output writes is registered here while it exists. SIGINT, SIGTERM and SIGHUP
// remove them (with async-signal-safe calls only) and then take their default action, so an
// interrupted export leaves the final path as it was and no temporary behind. SIGXFSZ (a file
// size limit, `ulimit -f`) is ignored, so that the write fails with EFBIG and the writer cleans
// up and reports, instead of the process dying with its temporary in place.
#pragma once

#include <filesystem>

namespace phasecast::io {

class TemporaryRegistration {
public:
    enum class Kind { File, Folder };  // a Folder holds files only (no subfolders)
    TemporaryRegistration() = default;
    // Registers `path` (installing the signal handlers on first use). Throws std::length_error
    // when the path is too long or every slot is taken.
    TemporaryRegistration(const std::filesystem::path& path, Kind kind);
    ~TemporaryRegistration() { release(); }
    TemporaryRegistration(TemporaryRegistration&& other) noexcept : slot_(other.slot_) { other.slot_ = -1; }
    TemporaryRegistration& operator=(TemporaryRegistration&& other) noexcept;
    TemporaryRegistration(const TemporaryRegistration&) = delete;
    TemporaryRegistration& operator=(const TemporaryRegistration&) = delete;

    // Forgets the path (after it was renamed into place or removed).
    void release() noexcept;

private:
    int slot_ = -1;
};

// Removes every registered temporary now; async-signal-safe. Called by the signal handlers.
void removeRegisteredTemporaries() noexcept;

// How many temporaries are registered now (tests).
int registeredTemporaryCount() noexcept;

}  // namespace phasecast::io
