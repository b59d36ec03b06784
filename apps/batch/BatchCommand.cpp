// phasecast batch COHORT --out DIR [--shard I/N] [--jobs J] [--resume] [--summarize]: renders
// the shard's items of a cohort manifest (Cohort.h) in worker processes (WorkerPool.h), each
// into DIR/<id>/ with its done.json (DoneRecord.h); records the shard's outcomes and, for the
// whole cohort or with --summarize, merges every shard's into DIR/summary.json (Summary.h).
#include "commands/Commands.h"
#include "commands/CommandLine.h"

#include "batch/BatchOutput.h"
#include "batch/BatchProgress.h"
#include "batch/Cohort.h"
#include "batch/DoneRecord.h"
#include "batch/ItemRunner.h"
#include "batch/Shard.h"
#include "batch/Summary.h"
#include "batch/WorkerPool.h"

#include "Options.h"
#include "io/InputError.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <memory>

namespace phasecast::app {

namespace fs = std::filesystem;
using namespace batch;

namespace {
int runOneItem(const Cohort& cohort, const BatchArgs& args) {
    const auto it = std::find_if(cohort.items.begin(), cohort.items.end(), [&](const CohortItem& i) { return i.id == args.item; });
    if (it == cohort.items.end()) throw UsageError("--item: the cohort has no item '" + args.item + "'");
    if (std::getenv("PHASECAST_BATCH_SLOTS")) {
        // A worker of a batch: end with it rather than render for nobody.
        const pid_t parent = ::getppid();
        ::prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (::getppid() != parent) return 1;
    }
    return runItem(*it, args.outDir, args.overwrite);
}

int summarize(const Cohort& cohort, const BatchArgs& args) {
    const std::vector<ItemOutcome> merged = mergeShardRecords(cohort, args.outDir);
    writeSummary(args.outDir, cohort, merged);
    printTable(stderr, merged, false);
    return exitCodeFor(merged);
}

fs::path thisExecutable() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw std::runtime_error("cannot find the phasecast executable (/proc/self/exe): " + ec.message());
    return self;
}
}  // namespace

int runBatch(const BatchArgs& args) {
    if (args.outDir.empty()) throw UsageError("batch: --out DIR is needed");
    const Cohort cohort = readCohort(args.cohort);
    if (!args.item.empty()) return runOneItem(cohort, args);
    if (args.summarize) return summarize(cohort, args);

    const Shard shard = resolveShard(args.shard, processEnvironment());
    const std::vector<std::size_t> mine = shardItems(cohort.items.size(), shard);
    std::error_code ec;
    fs::create_directories(args.outDir, ec);
    if (!fs::is_directory(args.outDir)) throw io::InputError(args.outDir, "--out", "cannot create the output folder");
    const std::string started = utcTimestamp();

    std::vector<ItemOutcome> outcomes;
    std::vector<std::size_t> toRender;
    for (std::size_t i : mine) {
        const CohortItem& item = cohort.items[i];
        if (args.resume) {
            const auto why = whyNotDone(item, args.outDir / item.id);
            if (!why) {
                // A finished item's folder is whole; what a killed re-run of it left goes.
                fs::remove_all(partialDir(args.outDir) / item.id, ec);
                outcomes.push_back({i, item.id, ItemStatus::Skipped, 0, "", "", 0.0});
                continue;
            }
            if (!args.quiet && fs::exists(args.outDir / item.id)) std::fprintf(stderr, "batch: %s is redone: %s\n", item.id.c_str(), why->c_str());
        }
        toRender.push_back(i);
    }
    if (!args.quiet)
        std::fprintf(stderr, "batch: shard %zu/%zu (%s): %zu of %zu item(s); %zu verified and skipped, %zu to render, --jobs %d\n",
                     shard.index, shard.count, shard.source.c_str(), mine.size(), cohort.items.size(), outcomes.size(),
                     toRender.size(), args.jobs);

    BatchProgress progress(toRender.size(), !args.quiet);
    WorkerOptions options{thisExecutable(), fs::absolute(args.cohort), fs::absolute(args.outDir), args.jobs, args.overwrite};
    runWorkers(cohort, toRender, options, [&](const ItemOutcome& o) {
        outcomes.push_back(o);
        progress.finished(o);
    });
    progress.close();
    fs::remove(partialDir(args.outDir), ec);  // only when empty: other shards may be mid-item
    std::sort(outcomes.begin(), outcomes.end(), [](const ItemOutcome& a, const ItemOutcome& b) { return a.index < b.index; });
    writeShardRecord(args.outDir, cohort, shard, outcomes, started);
    if (shard.count == 1) return summarize(cohort, args);
    printTable(stderr, outcomes, false);
    return exitCodeFor(outcomes);
}

Command addBatchCommand(CLI::App& cli) {
    auto args = std::make_shared<BatchArgs>();
    BatchArgs& a = *args;
    auto* cmd = cli.add_subcommand("batch", "render a cohort manifest (JSON or CSV), sharded, resumable (docs/BATCH.md)");
    cmd->add_option("cohort", a.cohort, "cohort manifest (.json or .csv)")->required();
    cmd->add_option("--out", a.outDir, "output folder: DIR/<item id>/...")->required();
    cmd->add_option("--shard", a.shard, "render items I, I+N, ... (default: SLURM array task, Kubernetes completion index, or all)");
    cmd->add_option("--jobs", a.jobs, "items rendered at once on this machine")->check(CLI::Range(1, 64))->capture_default_str();
    cmd->add_flag("--resume", a.resume, "skip items whose done.json matches and whose outputs verify");
    cmd->add_flag("--summarize", a.summarize, "merge the shards' records into DIR/summary.json; render nothing");
    cmd->add_flag("--quiet", a.quiet, "no progress output");
    cmd->add_flag("--overwrite", a.overwrite, "write into item folders batch did not make (replaces only files it wrote)");
    cmd->add_option("--item", a.item, "render only this item, in this process (what each worker runs)");
    return {cmd, [args] { return runBatch(*args); }};
}

}  // namespace phasecast::app
