// Merging shard records into the summary: the newest record of an item wins, an item that no
// shard ran or whose outputs do not verify is missing, and the exit code follows the failure
// classes. And the progress line's rate and time left.
#include "batch/BatchOutput.h"
#include "batch/BatchProgress.h"
#include "batch/DoneRecord.h"
#include "batch/Summary.h"

#include "support/TestData.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace phasecast;
using namespace phasecast::app::batch;
namespace fs = std::filesystem;

namespace {
ItemOutcome outcome(const std::string& id, ItemStatus s, int exitCode = 0) {
    ItemOutcome o;
    o.id = id;
    o.status = s;
    o.exitCode = exitCode;
    o.failureClass = failureClassOf(exitCode);
    o.reason = exitCode ? "why" : "";
    return o;
}
}  // namespace

TEST(Summary, NewestRecordWinsAndUnverifiedOrUnrunItemsAreMissing) {
    const fs::path dir = test::scratchDir("batch-summary");
    std::ofstream(dir / "c.json") << R"([{"id": "a", "input": "a.nii"}, {"id": "b", "input": "b.nii"}, {"id": "c", "input": "c.nii"},
                                   {"id": "d", "input": "d.nii"}])";
    const Cohort cohort = readCohort(dir / "c.json");
    const fs::path out = dir / "out";
    fs::create_directories(out / "shards");
    std::ofstream(out / "shards/shard-0-of-2.json")
        << R"({"finished": "2026-01-01T00:00:00Z", "items": [{"id": "a", "status": "failed", "exit_code": 3, "class": "input", "reason": "old"}]})";
    std::ofstream(out / "shards/shard-0-of-1.json")
        << R"({"finished": "2026-01-02T00:00:00Z", "items": [{"id": "a", "status": "done"}, {"id": "b", "status": "failed", "exit_code": 4, "class": "gpu", "reason": "no context"}]})";
    std::ofstream(out / "shards/garbage.json") << "{ not json";
    // d: finished by a shard that was killed before it wrote its record.
    std::ofstream(dir / "d.nii") << "voxels";
    fs::create_directories(out / "d");
    std::ofstream(out / "d/phase_000.png") << "picture";
    writeJsonFile(out / "d/done.json", makeDoneRecord(cohort.items[3], {*stampOf(dir / "d.nii")}, out / "d", {}));
    const auto merged = mergeShardRecords(cohort, out);
    ASSERT_EQ(merged.size(), 4u);
    // a: the newer record says done, but there is no done.json to back it.
    EXPECT_EQ(merged[0].status, ItemStatus::Missing);
    EXPECT_NE(merged[0].reason.find("recorded as done, but no finished record"), std::string::npos) << merged[0].reason;
    EXPECT_EQ(merged[1].status, ItemStatus::Failed);
    EXPECT_EQ(merged[1].exitCode, 4);
    EXPECT_EQ(merged[1].reason, "no context");
    EXPECT_EQ(merged[2].status, ItemStatus::Missing);
    EXPECT_EQ(merged[2].reason, "no shard has run it");
    EXPECT_EQ(merged[3].status, ItemStatus::Done) << merged[3].reason;
    EXPECT_EQ(exitCodeFor(merged), 1);  // a gpu failure and missing items: mixed
}

TEST(Summary, ExitCodeIsTheSharedFailureClass) {
    EXPECT_EQ(exitCodeFor({outcome("a", ItemStatus::Done), outcome("b", ItemStatus::Skipped)}), 0);
    EXPECT_EQ(exitCodeFor({outcome("a", ItemStatus::Done), outcome("b", ItemStatus::Failed, 3), outcome("c", ItemStatus::Failed, 3)}), 3);
    EXPECT_EQ(exitCodeFor({outcome("a", ItemStatus::Failed, 2), outcome("b", ItemStatus::Failed, 3)}), 1);
    EXPECT_EQ(exitCodeFor({outcome("a", ItemStatus::Failed, 139)}), 1);  // a crash
    EXPECT_EQ(failureClassOf(139), "crashed");
    EXPECT_EQ(failureClassOf(5), "output");
}

TEST(Summary, ProgressLineGivesRateAndTimeLeft) {
    EXPECT_EQ(BatchProgress::describe(0, 12, 0.0), "0/12 items");
    EXPECT_EQ(BatchProgress::describe(3, 12, 60.0), "3/12 items, 3.00 items/min, ETA 3m 00s");
    EXPECT_EQ(BatchProgress::describe(10, 11, 50.0), "10/11 items, 12.00 items/min, ETA 0m 05s");
}
