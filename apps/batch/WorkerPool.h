// Runs cohort items in worker processes, `jobs` rendering at once and as many more loading
// their next item meanwhile, and reports each one's outcome as it ends.
//
// Why processes and not threads with one GL context each: a worker process owns its EGL
// display, context and driver state outright. HeadlessContext ends with eglTerminate, which in
// one process would pull the shared display from under every other thread's context; a driver
// or reader crash (a segfault in Mesa, VTK or a codec on a bad file) would take the whole cohort
// down instead of one item; and everything an item allocated, GPU memory included, is returned
// when its process exits, so a long cohort cannot creep. The price is a context and a shader
// build per item (tens of milliseconds on llvmpipe and on NVIDIA), small beside reading a 4D
// study and rendering its phases.
#pragma once

#include "batch/Cohort.h"
#include "ExitCode.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace phasecast::app::batch {

enum class ItemStatus { Done, Skipped, Failed, Missing };
const char* statusName(ItemStatus status);

struct ItemOutcome {
    std::size_t index = 0;  // position in the cohort
    std::string id;
    ItemStatus status = ItemStatus::Missing;
    int exitCode = 0;               // the worker's exit code (128 + signal when it was killed)
    std::string failureClass;       // usage, input, gpu, output, error, crashed
    std::string reason;             // the worker's last error line
    double seconds = 0.0;
};

// The exit-code class of a worker's exit code (0 = ""): apps/ExitCode.h's table.
using app::failureClassOf;

struct WorkerOptions {
    std::filesystem::path executable;  // this phasecast binary
    std::filesystem::path cohort;
    std::filesystem::path outDir;
    int jobs = 1;
    bool overwrite = false;  // passed on to every worker
};

// Runs `phasecast batch COHORT --out DIR --item ID` for each index; onFinished is called once
// per item, from one thread at a time.
void runWorkers(const Cohort& cohort, const std::vector<std::size_t>& indices, const WorkerOptions& options,
                const std::function<void(const ItemOutcome&)>& onFinished);

}  // namespace phasecast::app::batch
