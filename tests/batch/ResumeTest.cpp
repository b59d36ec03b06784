// Resume after a kill: a batch over ACDC patients is killed (SIGKILL to its process group, as
// a node failure or scancel would) once its first item is finished. Then one finished item's
// picture is torn (truncated, as a crash mid-write on a filesystem without atomic rename
// would leave it) and a half-written item is planted in the staging folder. `--resume` must
// skip exactly the items that verify (their done.json untouched), redo the torn one and every
// unfinished one, and leave no partial or temporary file anywhere.
#include "BatchSupport.h"

#include "support/RunCommand.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {
// Starts `phasecast batch` in its own process group; returns its pid (= the group).
pid_t startBatch(const fs::path& cohort, const fs::path& out) {
    const pid_t pid = fork();
    if (pid == 0) {
        setpgid(0, 0);
        const std::string c = cohort.string(), o = out.string();
        freopen("/dev/null", "w", stderr);
        execl(PHASECAST_BINARY, PHASECAST_BINARY, "batch", c.c_str(), "--out", o.c_str(), "--jobs", "1", "--quiet", (char*)nullptr);
        _exit(127);
    }
    setpgid(pid, pid);
    return pid;
}

std::vector<std::string> finishedItems(const fs::path& out, const std::vector<std::string>& ids) {
    std::vector<std::string> done;
    for (const auto& id : ids)
        if (fs::exists(out / id / "done.json")) done.push_back(id);
    return done;
}
}  // namespace

TEST(BatchResume, AfterAKillDoneItemsAreSkippedAndTheRestRedone) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    const auto patients = test::acdcPatients(6);
    ASSERT_GE(patients.size(), 4u);
    const fs::path dir = test::scratchDir("batch-resume");
    nlohmann::json items = nlohmann::json::array();
    std::vector<std::string> ids;
    for (const auto& p : patients) {
        ids.push_back(p.parent_path().filename().string());
        items.push_back({{"id", ids.back()}, {"input", p.string()}});
    }
    const fs::path cohort = dir / "cohort.json";
    std::ofstream(cohort) << nlohmann::json{{"defaults", {{"size", "40x40"}, {"phases", "all"}}}, {"items", items}}.dump();
    const fs::path out = dir / "out";

    const pid_t batch = startBatch(cohort, out);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (finishedItems(out, ids).empty() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    kill(-batch, SIGKILL);
    int status = 0;
    waitpid(batch, &status, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the workers die with their group
    const std::vector<std::string> before = finishedItems(out, ids);
    ASSERT_FALSE(before.empty()) << "no item finished within 60 s";
    ASSERT_LT(before.size(), ids.size()) << "the batch ended before it was killed: make the cohort larger";
    EXPECT_FALSE(fs::exists(out / "summary.json")) << "a killed batch wrote no summary";

    // A torn picture in a finished item, and a half-written item in the staging folder.
    const std::string torn = before[0];
    const fs::path tornPicture = out / torn / "phase_001.png";
    ASSERT_TRUE(fs::exists(tornPicture));
    const std::string goodBytes = test::fileBytes(tornPicture);
    fs::resize_file(tornPicture, goodBytes.size() / 2);
    const std::string halfItem = ids.back();
    fs::create_directories(out / ".partial" / halfItem);
    std::ofstream(out / ".partial" / halfItem / "phase_000.png") << "\x89PNG half";
    std::map<std::string, std::string> records;
    for (const auto& id : before) records[id] = test::fileBytes(out / id / "done.json");

    const auto r = test::runPhasecast("batch " + quoted(cohort.string()) + " --out " + quoted(out.string()) + " --resume");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(torn + " is redone"), std::string::npos) << r.output;
    const auto summary = test::readJson(out / "summary.json");
    EXPECT_EQ(summary["totals"]["skipped"].get<std::size_t>(), before.size() - 1);
    EXPECT_EQ(summary["totals"]["done"].get<std::size_t>(), ids.size() - before.size() + 1);
    EXPECT_EQ(summary["totals"]["failed"], 0);
    for (const auto& item : summary["items"]) {
        const std::string id = item["id"];
        const bool wasDone = records.count(id) && id != torn;
        EXPECT_EQ(item["status"], wasDone ? "skipped" : "done") << id;
        if (wasDone) {
            EXPECT_EQ(test::fileBytes(out / id / "done.json"), records[id]) << id << " was rendered again";
        }
    }
    EXPECT_EQ(test::fileBytes(tornPicture), goodBytes) << "the torn item was redone to the same picture";
    // No partial item, no temporary file of an atomic write, anywhere.
    EXPECT_FALSE(fs::exists(out / ".partial"));
    for (const auto& f : test::filesUnder(out)) EXPECT_EQ(f.find(".tmp"), std::string::npos) << f;
    for (const auto& id : ids) {
        const auto done = test::readJson(out / id / "done.json");
        std::vector<std::string> listed{"done.json"};
        for (const auto& o : done["outputs"]) listed.push_back(o["path"]);
        std::sort(listed.begin(), listed.end());
        EXPECT_EQ(test::filesUnder(out / id), listed) << id;
    }

    // Nothing is left to do: a second resume renders nothing.
    const auto again = test::runPhasecast("batch " + quoted(cohort.string()) + " --out " + quoted(out.string()) + " --resume --quiet");
    ASSERT_EQ(again.exitCode, 0) << again.output;
    EXPECT_EQ(test::readJson(out / "summary.json")["totals"]["skipped"].get<std::size_t>(), ids.size());
}
