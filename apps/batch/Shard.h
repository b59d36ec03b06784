// Which items of a cohort one process renders: shard I of N takes items I, I+N, I+2N, ...
// The shard comes from --shard I/N, else from the scheduler that started the process: a SLURM
// array task (SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_COUNT, or with the array's
// SLURM_ARRAY_TASK_MIN/MAX/STEP) or a Kubernetes Indexed Job (JOB_COMPLETION_INDEX with
// PHASECAST_SHARD_COUNT, which the Job sets to its completions). Without any: shard 0 of 1.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace phasecast::app::batch {

struct Shard {
    std::size_t index = 0;
    std::size_t count = 1;
    std::string source = "whole cohort";  // where it came from, for the log
};

using EnvLookup = std::function<std::optional<std::string>(const std::string& name)>;
EnvLookup processEnvironment();

// Throws UsageError for a malformed --shard or environment value, or an index >= count.
Shard parseShard(const std::string& text);  // "I/N"
Shard resolveShard(const std::string& flag, const EnvLookup& env);

// The cohort positions of the shard's items, ascending.
std::vector<std::size_t> shardItems(std::size_t itemCount, const Shard& shard);

}  // namespace phasecast::app::batch
