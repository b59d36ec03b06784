// One cohort item, rendered in this process: `phasecast batch COHORT --out DIR --item ID`,
// which the batch runs as a worker process per item (WorkerPool.h says why). The item is
// rendered into DIR/.partial/<id>/, its done.json written there last, and then moved to
// DIR/<id> (renamed whole when new; file by file into an existing folder of its own,
// ItemFolder.h): a killed item leaves only DIR/.partial/<id>, which the next run of that item
// clears, and never touches a file of DIR/<id> that its record does not list.
#pragma once

#include "batch/Cohort.h"

#include <filesystem>

namespace phasecast::app::batch {

// Where unfinished items are rendered.
std::filesystem::path partialDir(const std::filesystem::path& outDir);

// Renders the item; returns 0. Errors propagate as the command's exceptions (UsageError,
// io::InputError, io::OutputError, render::ContextError, ...), which main() turns into the exit
// code. An existing DIR/<id> is written into by ItemFolder.h's rules (`overwrite` lets batch
// add its files to a folder it did not make).
int runItem(const CohortItem& item, const std::filesystem::path& outDir, bool overwrite);

}  // namespace phasecast::app::batch
