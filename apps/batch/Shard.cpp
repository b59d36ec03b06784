#include "batch/Shard.h"

#include "Options.h"

#include <charconv>
#include <cstdlib>

namespace phasecast::app::batch {

namespace {
std::size_t whole(const std::string& text, const std::string& what) {
    std::size_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty())
        throw UsageError(what + ": expected a whole number, got '" + text + "'");
    return v;
}

Shard checked(Shard s) {
    if (s.count < 1 || s.count > 1000000) throw UsageError("shard: the count must be in 1..1000000 (" + s.source + ")");
    if (s.index >= s.count)
        throw UsageError("shard: index " + std::to_string(s.index) + " is not below the count " + std::to_string(s.count) +
                         " (" + s.source + ")");
    return s;
}
}  // namespace

EnvLookup processEnvironment() {
    return [](const std::string& name) -> std::optional<std::string> {
        const char* v = std::getenv(name.c_str());
        if (!v || !*v) return std::nullopt;
        return std::string(v);
    };
}

Shard parseShard(const std::string& text) {
    const auto slash = text.find('/');
    if (slash == std::string::npos) throw UsageError("--shard: expected I/N (shard I of N, from 0), got '" + text + "'");
    Shard s;
    s.index = whole(text.substr(0, slash), "--shard I/N: I");
    s.count = whole(text.substr(slash + 1), "--shard I/N: N");
    s.source = "--shard " + text;
    return checked(s);
}

Shard resolveShard(const std::string& flag, const EnvLookup& env) {
    if (!flag.empty()) return parseShard(flag);
    if (const auto id = env("SLURM_ARRAY_TASK_ID")) {
        Shard s;
        const std::size_t task = whole(*id, "SLURM_ARRAY_TASK_ID");
        const auto min = env("SLURM_ARRAY_TASK_MIN"), max = env("SLURM_ARRAY_TASK_MAX"), step = env("SLURM_ARRAY_TASK_STEP");
        const std::size_t lo = min ? whole(*min, "SLURM_ARRAY_TASK_MIN") : 0;
        const std::size_t by = step ? whole(*step, "SLURM_ARRAY_TASK_STEP") : 1;
        if (by < 1 || task < lo || (task - lo) % by != 0)
            throw UsageError("SLURM_ARRAY_TASK_ID " + *id + " is not on the array's range (min " + std::to_string(lo) + ", step " +
                             std::to_string(by) + ")");
        s.index = (task - lo) / by;
        if (const auto count = env("SLURM_ARRAY_TASK_COUNT")) s.count = whole(*count, "SLURM_ARRAY_TASK_COUNT");
        else if (max) s.count = (whole(*max, "SLURM_ARRAY_TASK_MAX") - lo) / by + 1;
        else throw UsageError("SLURM_ARRAY_TASK_ID is set but neither SLURM_ARRAY_TASK_COUNT nor SLURM_ARRAY_TASK_MAX");
        s.source = "SLURM array task " + *id;
        return checked(s);
    }
    if (const auto index = env("JOB_COMPLETION_INDEX")) {
        const auto count = env("PHASECAST_SHARD_COUNT");
        if (!count)
            throw UsageError("JOB_COMPLETION_INDEX is set but PHASECAST_SHARD_COUNT is not: set it to the Job's completions");
        Shard s;
        s.index = whole(*index, "JOB_COMPLETION_INDEX");
        s.count = whole(*count, "PHASECAST_SHARD_COUNT");
        s.source = "Kubernetes completion index " + *index;
        return checked(s);
    }
    return Shard{};
}

std::vector<std::size_t> shardItems(std::size_t itemCount, const Shard& shard) {
    std::vector<std::size_t> out;
    for (std::size_t i = shard.index; i < itemCount; i += shard.count) out.push_back(i);
    return out;
}

}  // namespace phasecast::app::batch
