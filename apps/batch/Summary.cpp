#include "batch/Summary.h"

#include "batch/BatchOutput.h"
#include "batch/DoneRecord.h"

#include <map>
#include <set>
#include <unistd.h>

namespace phasecast::app::batch {

namespace fs = std::filesystem;

namespace {
nlohmann::ordered_json outcomeJson(const ItemOutcome& o) {
    nlohmann::ordered_json j;
    j["id"] = o.id;
    j["status"] = statusName(o.status);
    j["seconds"] = o.seconds;
    if (o.status == ItemStatus::Failed || o.status == ItemStatus::Missing) {
        j["exit_code"] = o.exitCode;
        j["class"] = o.failureClass;
        j["reason"] = o.reason;
    }
    return j;
}

ItemStatus statusFrom(const std::string& s) {
    if (s == "done") return ItemStatus::Done;
    if (s == "skipped") return ItemStatus::Skipped;
    if (s == "failed") return ItemStatus::Failed;
    return ItemStatus::Missing;
}

std::string hostName() {
    char buf[256] = {};
    ::gethostname(buf, sizeof buf - 1);
    return buf;
}

nlohmann::ordered_json counts(const std::vector<ItemOutcome>& items) {
    std::map<std::string, int> n{{"done", 0}, {"skipped", 0}, {"failed", 0}, {"missing", 0}};
    for (const auto& o : items) ++n[statusName(o.status)];
    return {{"items", items.size()}, {"done", n["done"]}, {"skipped", n["skipped"]}, {"failed", n["failed"]}, {"missing", n["missing"]}};
}
}  // namespace

fs::path shardRecordPath(const fs::path& outDir, const Shard& shard) {
    return outDir / "shards" / ("shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json");
}

void writeShardRecord(const fs::path& outDir, const Cohort& cohort, const Shard& shard, const std::vector<ItemOutcome>& outcomes,
                      const std::string& startedUtc) {
    nlohmann::ordered_json j;
    j["cohort"] = fs::absolute(cohort.file).string();
    j["shard"] = {{"index", shard.index}, {"count", shard.count}, {"source", shard.source}};
    j["host"] = hostName();
    j["started"] = startedUtc;
    j["finished"] = utcTimestamp();
    j["totals"] = counts(outcomes);
    j["items"] = nlohmann::ordered_json::array();
    for (const auto& o : outcomes) j["items"].push_back(outcomeJson(o));
    std::error_code ec;
    fs::create_directories(outDir / "shards", ec);
    writeJsonFile(shardRecordPath(outDir, shard), j);
}

std::vector<ItemOutcome> mergeShardRecords(const Cohort& cohort, const fs::path& outDir) {
    // Newest record per item: records sorted by their finish time (then file time).
    struct Record {
        std::string finished;
        fs::file_time_type mtime;
        nlohmann::json items;
    };
    std::vector<Record> records;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(outDir / "shards", ec)) {
        if (e.path().extension() != ".json") continue;
        const auto j = readJsonFile(e.path());
        if (!j || !j->contains("items") || !(*j)["items"].is_array()) continue;
        records.push_back({j->value("finished", ""), fs::last_write_time(e.path(), ec), (*j)["items"]});
    }
    std::sort(records.begin(), records.end(), [](const Record& a, const Record& b) {
        return a.finished != b.finished ? a.finished < b.finished : a.mtime < b.mtime;
    });
    std::map<std::string, nlohmann::json> latest;
    for (const auto& r : records)
        for (const auto& item : r.items)
            if (item.contains("id") && item["id"].is_string()) latest[item["id"].get<std::string>()] = item;

    std::vector<ItemOutcome> out;
    for (std::size_t i = 0; i < cohort.items.size(); ++i) {
        const CohortItem& item = cohort.items[i];
        ItemOutcome o;
        o.index = i;
        o.id = item.id;
        const auto it = latest.find(item.id);
        if (it == latest.end()) {
            // A shard killed before it wrote its record (a time limit, a lost node) may still
            // have finished the item: its verified done.json says so.
            const auto why = whyNotDone(item, outDir / item.id);
            o.status = why ? ItemStatus::Missing : ItemStatus::Done;
            o.reason = why ? "no shard has run it" : "";
            out.push_back(o);
            continue;
        }
        const nlohmann::json& j = it->second;
        o.status = statusFrom(j.value("status", ""));
        o.seconds = j.value("seconds", 0.0);
        o.exitCode = j.value("exit_code", 0);
        o.failureClass = j.value("class", "");
        o.reason = j.value("reason", "");
        if (o.status == ItemStatus::Done || o.status == ItemStatus::Skipped)
            if (const auto why = whyNotDone(item, outDir / item.id)) {
                o.status = ItemStatus::Missing;
                o.reason = "recorded as done, but " + *why;
            }
        out.push_back(o);
    }
    return out;
}

void writeSummary(const fs::path& outDir, const Cohort& cohort, const std::vector<ItemOutcome>& items) {
    nlohmann::ordered_json j;
    j["cohort"] = fs::absolute(cohort.file).string();
    j["finished"] = utcTimestamp();
    j["totals"] = counts(items);
    j["items"] = nlohmann::ordered_json::array();
    for (const auto& o : items) j["items"].push_back(outcomeJson(o));
    writeJsonFile(outDir / "summary.json", j);
}

void printTable(std::FILE* out, const std::vector<ItemOutcome>& items, bool all) {
    std::size_t width = 4;
    for (const auto& o : items) width = std::max(width, o.id.size());
    bool header = false;
    for (const auto& o : items) {
        const bool listed = all || (o.status != ItemStatus::Done && o.status != ItemStatus::Skipped);
        if (!listed) continue;
        if (!header) std::fprintf(out, "%-*s  %-8s %8s  %s\n", int(width), "item", "status", "seconds", "reason");
        header = true;
        const std::string reason = o.failureClass.empty() ? o.reason : o.failureClass + " (exit " + std::to_string(o.exitCode) + "): " + o.reason;
        std::fprintf(out, "%-*s  %-8s %8.1f  %s\n", int(width), o.id.c_str(), statusName(o.status), o.seconds, reason.c_str());
    }
    const auto c = counts(items);
    std::fprintf(out, "batch: %d done, %d skipped, %d failed, %d missing, of %zu item(s)\n", c["done"].get<int>(),
                 c["skipped"].get<int>(), c["failed"].get<int>(), c["missing"].get<int>(), items.size());
}

int exitCodeFor(const std::vector<ItemOutcome>& items) {
    std::set<int> codes;
    for (const auto& o : items) {
        if (o.status == ItemStatus::Failed) {
            // A failure class of the table keeps its code; a crash or anything else is an error.
            const ExitCodeInfo* known = exitCodeInfo(o.exitCode);
            codes.insert(known && known->code != ExitCode::Ok && known->code != ExitCode::Error ? o.exitCode : toInt(ExitCode::Error));
        }
        if (o.status == ItemStatus::Missing) codes.insert(toInt(ExitCode::Error));
    }
    if (codes.empty()) return toInt(ExitCode::Ok);
    return codes.size() == 1 ? *codes.begin() : toInt(ExitCode::Error);
}

}  // namespace phasecast::app::batch
