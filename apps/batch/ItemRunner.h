// One cohort item, rendered in this process: `phasecast batch COHORT --out DIR --item ID`,
// which the batch runs as a worker process per item (WorkerPool.h says why). The item is
// rendered into DIR/.partial/<id>/, its done.json written there last, and the folder then
// renamed to DIR/<id>: DIR/<id> only ever holds a finished item, and a killed item leaves only
// DIR/.partial/<id>, which the next run of that item clears.
#pragma once

#include "batch/Cohort.h"

#include <filesystem>

namespace phasecast::app::batch {

// Where unfinished items are rendered.
std::filesystem::path partialDir(const std::filesystem::path& outDir);

// Renders the item; returns 0. Errors propagate as the command's exceptions (UsageError,
// io::InputError, render::ContextError, ...), which main() turns into the exit code.
int runItem(const CohortItem& item, const std::filesystem::path& outDir);

}  // namespace phasecast::app::batch
