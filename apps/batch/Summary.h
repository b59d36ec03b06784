// What a batch run did, item by item: each shard writes DIR/shards/shard-I-of-N.json with the
// outcomes of its items (shards write disjoint files), and the summary merges them into
// DIR/summary.json and a table on stderr. The exit code says whether every item is done.
#pragma once

#include "batch/Cohort.h"
#include "batch/Shard.h"
#include "batch/WorkerPool.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace phasecast::app::batch {

std::filesystem::path shardRecordPath(const std::filesystem::path& outDir, const Shard& shard);
void writeShardRecord(const std::filesystem::path& outDir, const Cohort& cohort, const Shard& shard,
                      const std::vector<ItemOutcome>& outcomes, const std::string& startedUtc);

// One outcome per cohort item, in cohort order: from the newest shard record that has the
// item, else Done when its done.json verifies (a shard killed before its record); an item
// with neither, or whose done/skipped outputs no longer verify (whyNotDone), is Missing.
std::vector<ItemOutcome> mergeShardRecords(const Cohort& cohort, const std::filesystem::path& outDir);
void writeSummary(const std::filesystem::path& outDir, const Cohort& cohort, const std::vector<ItemOutcome>& items);

// The table: one row per item that is not done, then the totals (done items are counted, not
// listed, unless `all`).
void printTable(std::FILE* out, const std::vector<ItemOutcome>& items, bool all);

// 0 when every item is done or skipped; else the failure class's exit code when all failed
// items share one (2, 3, 4, 5), else 1.
int exitCodeFor(const std::vector<ItemOutcome>& items);

}  // namespace phasecast::app::batch
