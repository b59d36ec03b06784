// What `phasecast batch` may touch in an item's folder DIR/<id>: only the files its own done.json
// lists. A folder batch did not make (no record of this item) is refused unless --overwrite, and
// even then batch only adds its files beside what is there; a redo replaces the files its record
// lists and removes those of them that it no longer makes (when they still hash as recorded);
// a file the user put there survives every run, rerun and --resume; no folder is ever removed.
// Records are read as data from a folder anyone may write into, so a listed path is used only
// when it is relative and stays below the folder (no "..", no link on the way), and only
// regular files are opened.
#pragma once

#include "batch/Cohort.h"

#include "fusion/Scene.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <set>
#include <string>

namespace phasecast::app::batch {

// Whether a path from a record names a file below the item's folder: relative, not empty, no
// "." or ".." component, no empty component, no backslash or NUL.
bool isPathBelowFolder(const std::string& path);

// Opens `relative` below `folder` for reading, refusing a link at any component (O_NOFOLLOW
// through openat) and anything but a regular file (a FIFO would block, a device never end).
// Returns the descriptor, or -1 with errno set (ELOOP for a link, EINVAL for a non-regular file).
int openBelow(const std::filesystem::path& folder, const std::string& relative);

// The outputs `itemDir/done.json` lists when it is a record of item `id` whose every path is
// below the folder; nullopt when there is no such record (a folder batch did not make, or one
// whose record it cannot trust). Paths as recorded (generic, relative).
std::optional<std::set<std::string>> recordedOutputs(const std::filesystem::path& itemDir, const std::string& id);

// Before the item is rendered: refuses (io::OutputError, exit 5) an item folder that exists and
// is not this item's (unless overwrite), and an input that lies inside the batch's outputs (the
// item's folder, DIR/.partial, DIR/shards, DIR/summary.json) or an item folder inside its input
// folder. `inputs` are the files and folders the item reads.
void checkItemFolder(const CohortItem& item, const std::filesystem::path& outDir, bool overwrite);
void checkInputsOutsideOutputs(const CohortItem& item, const std::vector<std::filesystem::path>& inputs,
                               const std::filesystem::path& outDir);

// Moves the finished item from `staging` (with its done.json) into `itemDir` by the rules above.
// A new folder is renamed into place whole; into an existing one, each file is renamed over the
// file of the same name, under an interim record that lists the old and the new outputs so that
// a kill half-way leaves a folder the next run still knows as its own.
void publishItem(const std::filesystem::path& staging, const std::filesystem::path& itemDir, const std::string& id,
                 bool overwrite);

}  // namespace phasecast::app::batch
