// Shards: for N in 1..5 the shards partition the cohort (every item in exactly one shard,
// shard I holding the items I mod N), and the shard is taken from --shard, a SLURM array task
// (count, or min/max/step) or a Kubernetes completion index, in that order.
#include "batch/Shard.h"

#include "Options.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace phasecast::app;
using namespace phasecast::app::batch;

namespace {
EnvLookup fakeEnv(std::map<std::string, std::string> vars) {
    return [vars](const std::string& name) -> std::optional<std::string> {
        const auto it = vars.find(name);
        if (it == vars.end()) return std::nullopt;
        return it->second;
    };
}
}  // namespace

TEST(Shard, EveryItemInExactlyOneShardForOneToFiveShards) {
    for (std::size_t items : {0u, 1u, 3u, 13u}) {
        for (std::size_t n = 1; n <= 5; ++n) {
            std::multiset<std::size_t> seen;
            for (std::size_t i = 0; i < n; ++i) {
                const auto mine = shardItems(items, Shard{i, n, "test"});
                for (std::size_t k : mine) {
                    EXPECT_EQ(k % n, i) << "shard " << i << "/" << n << " took item " << k;
                    seen.insert(k);
                }
                // Shards differ in size by at most one item: the work is spread evenly.
                EXPECT_LE(mine.size(), (items + n - 1) / n);
                EXPECT_GE(mine.size(), items / n);
            }
            ASSERT_EQ(seen.size(), items) << items << " items, " << n << " shards";
            for (std::size_t k = 0; k < items; ++k) EXPECT_EQ(seen.count(k), 1u) << "item " << k << " of " << items << ", N=" << n;
        }
    }
}

TEST(Shard, ExplicitFlag) {
    const Shard s = parseShard("2/5");
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 5u);
    EXPECT_THROW(parseShard("5/5"), UsageError);
    EXPECT_THROW(parseShard("1/0"), UsageError);
    EXPECT_THROW(parseShard("a/3"), UsageError);
    EXPECT_THROW(parseShard("3"), UsageError);
    EXPECT_THROW(parseShard("-1/3"), UsageError);
}

TEST(Shard, FromSlurmArray) {
    Shard s = resolveShard("", fakeEnv({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_MIN", "0"}}));
    EXPECT_EQ(s.index, 3u);
    EXPECT_EQ(s.count, 4u);
    // --array=5-8: task 7 is the third of four.
    s = resolveShard("", fakeEnv({{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_MIN", "5"}, {"SLURM_ARRAY_TASK_MAX", "8"}}));
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 4u);
    // --array=0-9:3 runs tasks 0, 3, 6, 9.
    s = resolveShard("", fakeEnv({{"SLURM_ARRAY_TASK_ID", "6"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "9"},
                                  {"SLURM_ARRAY_TASK_STEP", "3"}}));
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 4u);
    EXPECT_THROW(resolveShard("", fakeEnv({{"SLURM_ARRAY_TASK_ID", "1"}})), UsageError);
    EXPECT_THROW(resolveShard("", fakeEnv({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "2"}})), UsageError);
    EXPECT_THROW(resolveShard("", fakeEnv({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})), UsageError);
}

TEST(Shard, FromKubernetesIndexedJob) {
    const Shard s = resolveShard("", fakeEnv({{"JOB_COMPLETION_INDEX", "1"}, {"PHASECAST_SHARD_COUNT", "3"}}));
    EXPECT_EQ(s.index, 1u);
    EXPECT_EQ(s.count, 3u);
    EXPECT_THROW(resolveShard("", fakeEnv({{"JOB_COMPLETION_INDEX", "1"}})), UsageError);
}

TEST(Shard, FlagBeatsSchedulerAndDefaultIsWholeCohort) {
    const auto slurm = fakeEnv({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}, {"JOB_COMPLETION_INDEX", "0"},
                                {"PHASECAST_SHARD_COUNT", "9"}});
    EXPECT_EQ(resolveShard("0/3", slurm).count, 3u);
    EXPECT_EQ(resolveShard("", slurm).count, 2u);  // SLURM before Kubernetes
    const Shard whole = resolveShard("", fakeEnv({}));
    EXPECT_EQ(whole.index, 0u);
    EXPECT_EQ(whole.count, 1u);
}
