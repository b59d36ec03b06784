// What an input may be: a regular file (after links), never a FIFO, a device or a folder where a
// file is expected (opening a FIFO would wait forever; a device may never end); and where a
// header's detached data may lie: inside the header's own folder tree, so that a header cannot
// make the tool read ../../etc/passwd or an absolute path elsewhere. Shared by every reader.
#pragma once

#include <filesystem>
#include <string>

namespace phasecast::io {

// Throws InputError(file, field, ...) when `file` does not exist ("no such file") or is not a
// regular file once links are followed ("is a FIFO, not a regular file").
void requireRegularFile(const std::filesystem::path& file, const std::string& field = "");

// The data file a header names in `field` (`candidate` is the header's folder joined with what
// the field says). Links resolved, it must be a regular file inside the header's folder tree;
// else InputError(header, field, ...). Registers it as an input of the command. Returns it
// resolved.
std::filesystem::path resolveDetachedData(const std::filesystem::path& header, const std::filesystem::path& candidate,
                                          const std::string& field);

}  // namespace phasecast::io
