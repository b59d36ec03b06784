// Progress of a batch on stderr: items finished out of the total, the rate in items per
// minute and the time left at that rate. On a terminal one bar rewritten in place; otherwise
// (SLURM and Kubernetes logs) one line per finished item.
#pragma once

#include "batch/WorkerPool.h"

#include <chrono>
#include <cstddef>
#include <string>

namespace phasecast::app::batch {

class BatchProgress {
public:
    BatchProgress(std::size_t total, bool enabled);
    void finished(const ItemOutcome& outcome);
    void close();  // ends the bar's line

    // "12/40 items, 3.1 items/min, ETA 9m 02s"
    static std::string describe(std::size_t done, std::size_t total, double elapsedSeconds);

private:
    std::size_t total_;
    std::size_t done_ = 0;
    bool enabled_;
    bool tty_;
    bool open_ = false;
    std::chrono::steady_clock::time_point started_;
};

}  // namespace phasecast::app::batch
