#include "batch/WorkerPool.h"

#include "batch/RenderSlot.h"

#include "io/TextFields.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace phasecast::app::batch {

namespace fs = std::filesystem;

const char* statusName(ItemStatus s) {
    switch (s) {
    case ItemStatus::Done: return "done";
    case ItemStatus::Skipped: return "skipped";
    case ItemStatus::Failed: return "failed";
    case ItemStatus::Missing: return "missing";
    }
    return "?";
}

namespace {

struct Child {
    int exitCode = -1;
    std::string output;  // the worker's stdout and stderr
};

// The worker's last "phasecast: ..." line, which main() prints for every error it maps to an
// exit code; else its last line.
std::string reasonFrom(const std::string& output, int exitCode) {
    std::string last, lastError;
    std::size_t start = 0;
    while (start < output.size()) {
        std::size_t end = output.find('\n', start);
        if (end == std::string::npos) end = output.size();
        const std::string line = io::trimmed(std::string_view(output).substr(start, end - start));
        if (!line.empty()) last = line;
        if (io::startsWith(line, "phasecast: ")) lastError = line.substr(11);
        start = end + 1;
    }
    if (exitCode > 128) return "killed by signal " + std::to_string(exitCode - 128) + (last.empty() ? "" : " after: " + last);
    if (!lastError.empty()) return lastError;
    return last.empty() ? "exit code " + std::to_string(exitCode) : last;
}

Child spawnAndWait(const std::vector<std::string>& args, const std::vector<std::string>& env) {
    int pipeFds[2];
    if (::pipe2(pipeFds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, pipeFds[1], 1);  // dup2 clears close-on-exec
    posix_spawn_file_actions_adddup2(&actions, pipeFds[1], 2);
    std::vector<char*> argv, envp;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    pid_t pid = -1;
    const int rc = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipeFds[1]);
    Child child;
    if (rc != 0) {
        ::close(pipeFds[0]);
        child.exitCode = 1;
        child.output = "phasecast: cannot start a worker process (" + args[0] + "): " + std::strerror(rc);
        return child;
    }
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(pipeFds[0], buf, sizeof buf);
        if (n > 0) {
            child.output.append(buf, std::size_t(n));
            if (child.output.size() > 65536) child.output.erase(0, child.output.size() - 32768);  // keep the tail
        } else if (n == 0 || errno != EINTR) {
            break;
        }
    }
    ::close(pipeFds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    child.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return child;
}

// A private folder for the render-slot locks of this batch run.
fs::path makeSlotFolder() {
    std::string pattern = (fs::temp_directory_path() / "phasecast-batch-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot make a temporary folder for the render slots");
    return pattern;
}

}  // namespace

void runWorkers(const Cohort& cohort, const std::vector<std::size_t>& indices, const WorkerOptions& options,
                const std::function<void(const ItemOutcome&)>& onFinished) {
    if (indices.empty()) return;
    const fs::path slots = makeSlotFolder();
    std::vector<std::string> env;
    const std::string slotVariable = "PHASECAST_BATCH_SLOTS=";
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, slotVariable.c_str(), slotVariable.size()) != 0) env.emplace_back(*e);
    env.push_back(slotVariable + RenderSlot::environmentValue(slots, options.jobs));

    std::atomic<std::size_t> next{0};
    std::mutex report;
    const auto worker = [&] {
        for (std::size_t k; (k = next++) < indices.size();) {
            const CohortItem& item = cohort.items[indices[k]];
            const auto started = std::chrono::steady_clock::now();
            std::vector<std::string> args{options.executable.string(), "batch", options.cohort.string(), "--out",
                                          options.outDir.string(), "--item", item.id};
            if (options.overwrite) args.push_back("--overwrite");
            const Child child = spawnAndWait(args, env);
            ItemOutcome o;
            o.index = indices[k];
            o.id = item.id;
            o.exitCode = child.exitCode;
            o.status = child.exitCode == 0 ? ItemStatus::Done : ItemStatus::Failed;
            o.failureClass = failureClassOf(child.exitCode);
            if (child.exitCode != 0) o.reason = reasonFrom(child.output, child.exitCode);
            o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            std::lock_guard lock(report);
            onFinished(o);
        }
    };
    // jobs render at once; as many more load their item meanwhile (RenderSlot).
    const std::size_t threads = std::min(indices.size(), std::size_t(2 * options.jobs));
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    std::error_code ec;
    fs::remove_all(slots, ec);
}

}  // namespace phasecast::app::batch
