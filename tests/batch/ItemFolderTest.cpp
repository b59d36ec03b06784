// What batch may touch (issue 24), end to end on a tiny phantom (16^3, two phases; no data set
// needed): a user's file in an item folder survives a run, --overwrite, a rerun, --resume and a
// redo with other settings; an input inside the output is refused with exit 5 before anything
// is written; and a forged done.json makes batch open nothing outside DIR. Opens are detected
// with inotify (IN_OPEN, IN_ACCESS) on sentinel files outside DIR, which sees root's opens too
// (chmod 000 alone does not stop root), and a FIFO sentinel that an open would block on.
#include "BatchSupport.h"

#include "support/RunCommand.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

// A phantom volume (mr.nii.gz) in `dir`, made by the phasecast under test.
fs::path tinyPhantom(const fs::path& dir) {
    const auto r = test::runPhasecast("phantom --out " + quoted(dir.string()) + " --size 16 --phases 2");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return dir / "mr.nii.gz";
}

fs::path writeCohort(const fs::path& file, const std::string& id, const std::string& input, const std::string& phases) {
    std::ofstream(file) << nlohmann::json{{"defaults", {{"size", "16x16"}, {"phases", phases}}},
                                          {"items", {{{"id", id}, {"input", input}}}}}.dump();
    return file;
}

test::CommandResult batch(const fs::path& cohort, const fs::path& out, const std::string& flags = "") {
    return test::runPhasecast("batch " + quoted(cohort.string()) + " --out " + quoted(out.string()) + " --quiet " + flags);
}

std::vector<std::string> listed(const fs::path& itemDir) {
    std::vector<std::string> out;
    const nlohmann::json record = test::readJson(itemDir / "done.json");
    for (const auto& o : record["outputs"]) out.push_back(o["path"]);
    return out;
}

// Counts opens and reads of the watched files from construction on.
class OpenWatch {
public:
    OpenWatch() : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {}
    ~OpenWatch() { ::close(fd_); }
    void watch(const fs::path& file) { EXPECT_GE(inotify_add_watch(fd_, file.c_str(), IN_OPEN | IN_ACCESS), 0) << file; }
    int events() {
        alignas(inotify_event) char buf[4096];
        int n = 0;
        for (ssize_t len; (len = ::read(fd_, buf, sizeof buf)) > 0;)
            for (char* p = buf; p < buf + len; p += sizeof(inotify_event) + reinterpret_cast<inotify_event*>(p)->len) ++n;
        return n;
    }

private:
    int fd_;
};

}  // namespace

TEST(BatchItemFolder, UserFilesSurviveARunOverwriteARerunResumeAndARedo) {
    const fs::path dir = test::scratchDir("batch-user-files");
    const fs::path mr = tinyPhantom(dir / "ph");
    const fs::path out = dir / "out", item = out / "mr";
    fs::create_directories(item / "sub");
    std::ofstream(item / "sub" / "thesis.tex") << "work";
    const fs::path cohort = writeCohort(dir / "cohort.json", "mr", mr.string(), "0-1");

    // A folder batch did not make: refused, untouched.
    const auto refused = batch(cohort, out);
    EXPECT_EQ(refused.exitCode, 5) << refused.output;
    EXPECT_NE(refused.output.find("not made by phasecast batch"), std::string::npos) << refused.output;
    EXPECT_EQ(test::filesUnder(item), (std::vector<std::string>{"sub/thesis.tex"}));
    EXPECT_EQ(test::readJson(out / "summary.json")["items"][0]["class"], "output");

    // --overwrite adds the item's files beside the user's.
    const auto added = batch(cohort, out, "--overwrite");
    ASSERT_EQ(added.exitCode, 0) << added.output;
    EXPECT_EQ(listed(item), (std::vector<std::string>{"phase_000.png", "phase_001.png"}));
    EXPECT_EQ(test::fileBytes(item / "sub" / "thesis.tex"), "work");

    // A note beside the pictures survives a plain rerun and --resume (which skips the item).
    std::ofstream(item / "notes.txt") << "LV looks fine";
    const std::string picture = test::fileBytes(item / "phase_001.png");
    const auto rerun = batch(cohort, out);
    ASSERT_EQ(rerun.exitCode, 0) << rerun.output;
    const auto resumed = batch(cohort, out, "--resume");
    ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
    EXPECT_EQ(test::readJson(out / "summary.json")["totals"]["skipped"], 1) << "the user's files do not make the item undone";
    EXPECT_EQ(test::filesUnder(item), (std::vector<std::string>{"done.json", "notes.txt", "phase_000.png", "phase_001.png", "sub/thesis.tex"}));

    // A redo with other settings replaces its own files, removes the one it no longer makes,
    // and keeps the user's.
    writeCohort(cohort, "mr", mr.string(), "1");
    const auto redone = batch(cohort, out, "--resume");
    ASSERT_EQ(redone.exitCode, 0) << redone.output;
    EXPECT_EQ(test::readJson(out / "summary.json")["totals"]["done"], 1);
    EXPECT_EQ(test::filesUnder(item), (std::vector<std::string>{"done.json", "notes.txt", "phase_001.png", "sub/thesis.tex"}));
    EXPECT_EQ(listed(item), (std::vector<std::string>{"phase_001.png"}));
    EXPECT_EQ(test::fileBytes(item / "phase_001.png"), picture) << "the same picture as before";
    EXPECT_EQ(test::fileBytes(item / "notes.txt"), "LV looks fine");
    EXPECT_EQ(test::fileBytes(item / "sub" / "thesis.tex"), "work");

    // A user's file where the item would write one: refused, untouched, even with --overwrite.
    writeCohort(cohort, "mr", mr.string(), "0-1");
    std::ofstream(item / "phase_000.png") << "my own drawing";
    for (const char* flags : {"", "--overwrite"}) {
        const auto collide = batch(cohort, out, flags);
        EXPECT_EQ(collide.exitCode, 5) << collide.output;
        EXPECT_NE(collide.output.find("is not a file this item wrote"), std::string::npos) << collide.output;
        EXPECT_EQ(test::fileBytes(item / "phase_000.png"), "my own drawing");
        EXPECT_EQ(listed(item), (std::vector<std::string>{"phase_001.png"})) << "the record stays as it was";
    }
    EXPECT_FALSE(fs::exists(out / ".partial"));
}

TEST(BatchItemFolder, AnInputInsideTheOutputIsRefusedBeforeAnythingIsWritten) {
    const fs::path dir = test::scratchDir("batch-input-in-output");
    const fs::path mr = tinyPhantom(dir / "ph");
    fs::create_directories(dir / "data");
    fs::copy_file(mr, dir / "data" / "mr.nii.gz");
    const std::string bytes = test::fileBytes(dir / "data" / "mr.nii.gz");
    // Item "data" reads data/mr.nii.gz; --out is the manifest's folder: DIR/data holds the input.
    const fs::path cohort = writeCohort(dir / "cohort.json", "data", "data/mr.nii.gz", "0");
    for (const char* flags : {"", "--overwrite", "--resume"}) {
        const auto r = batch(cohort, dir, flags);
        EXPECT_EQ(r.exitCode, 5) << flags << ": " << r.output;
        EXPECT_NE(r.output.find("an input of item 'data'"), std::string::npos) << r.output;
        EXPECT_EQ(test::fileBytes(dir / "data" / "mr.nii.gz"), bytes) << "the input is intact";
        EXPECT_EQ(test::filesUnder(dir / "data"), (std::vector<std::string>{"mr.nii.gz"})) << "nothing was written beside it";
        EXPECT_FALSE(fs::exists(dir / ".partial"));
    }
}

TEST(BatchItemFolder, AForgedRecordOpensNothingOutsideTheOutput) {
    const fs::path dir = test::scratchDir("batch-forged-record");
    const fs::path mr = tinyPhantom(dir / "ph");
    const fs::path out = dir / "cohort-out", item = out / "p";
    const fs::path cohort = writeCohort(dir / "cohort.json", "p", mr.string(), "0");
    ASSERT_EQ(batch(cohort, out).exitCode, 0);
    const nlohmann::json genuine = test::readJson(item / "done.json");

    // Sentinels outside DIR: unreadable, large (sparse, 1 GiB), a FIFO, a folder holding one.
    const fs::path victim = dir / "victim.txt", big = dir / "big.bin", fifo = dir / "fifo", outside = dir / "outside";
    std::ofstream(victim) << "secret";
    std::ofstream(big).close();
    fs::resize_file(big, std::uintmax_t(1) << 30);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    fs::create_directories(outside);
    std::ofstream(outside / "x.png") << "outside";
    fs::create_symlink(victim, item / "link.png");
    fs::create_symlink(fifo, item / "pipe.png");
    fs::create_symlink(outside, item / "linked");
    const auto entry = [](const std::string& path, std::uintmax_t size) {
        return nlohmann::json{{"path", path}, {"size", size}, {"sha256", std::string(64, '0')}};
    };
    std::vector<nlohmann::json> forged;
    // Paths that climb out or are absolute: refused before anything is opened.
    nlohmann::json climbing = genuine;
    for (const auto& p : {big.string(), std::string("../../victim.txt"), std::string("sub/../../../victim.txt")})
        climbing["outputs"].push_back(entry(p, p == big.string() ? std::uintmax_t(1) << 30 : 6));
    climbing["inputs"].push_back({{"path", (out / ".." / "victim.txt").string()}, {"size", 6}, {"mtime_ns", 0}});
    forged.push_back(climbing);
    // Paths below the folder that are links out of it (to a file, a FIFO, a folder).
    nlohmann::json linked = genuine;
    for (const char* p : {"link.png", "pipe.png", "linked/x.png"}) linked["outputs"].push_back(entry(p, 6));
    forged.push_back(linked);

    OpenWatch watch;  // before chmod 000: a user other than root may only watch what it can read
    for (const auto& f : {victim, big, outside / "x.png"}) watch.watch(f);
    fs::permissions(victim, fs::perms::none);
    for (std::size_t k = 0; k < forged.size(); ++k) {
        SCOPED_TRACE("forged record " + std::to_string(k));
        std::ofstream(item / "done.json") << forged[k].dump();
        // timeout: an open of the FIFO would block; let it fail the test instead of hanging it.
        for (const char* flags : {"--resume", "--summarize"}) {
            const auto r = test::runCommand("timeout 60 " + quoted(PHASECAST_BINARY),
                                            "batch " + quoted(cohort.string()) + " --out " + quoted(out.string()) + " --quiet " + flags);
            EXPECT_NE(r.exitCode, 124) << flags << ": batch blocked (it opened the FIFO): " << r.output;
        }
        EXPECT_EQ(watch.events(), 0) << "a file outside DIR was opened or read";
        EXPECT_TRUE(fs::is_symlink(item / "link.png")) << "a link is never followed, nor removed";
    }
    // The record with links was redone: the picture verifies again, the links are left alone.
    EXPECT_EQ(listed(item), (std::vector<std::string>{"phase_000.png"}));
    fs::permissions(victim, fs::perms::owner_all);
    fs::remove(big);
}
