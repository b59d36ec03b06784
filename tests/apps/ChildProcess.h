// A phasecast run that a fault-injection test can watch and interrupt: started through
// `/bin/sh -c "exec ..."` (so that a `ulimit` or `setpriv` prefix applies and the process id is
// phasecast's own), with extra environment variables, its output to a file; waited for with a
// deadline, giving how it ended, how long it took and its peak memory (wait4's rusage).
#pragma once

#include <chrono>
#include <csignal>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace phasecast::test {

struct ChildResult {
    bool finished = false;   // false: still running at the deadline (it was killed)
    int exitCode = -1;       // when it exited
    int signal = 0;          // when a signal ended it
    double seconds = 0.0;
    long maxRssKiB = 0;
    std::string output;
};

class ChildProcess {
public:
    ChildProcess(const std::string& shellCommand, const std::string& outputFile,
                 const std::map<std::string, std::string>& environment = {})
        : outputFile_(outputFile), started_(std::chrono::steady_clock::now()) {
        pid_ = ::fork();
        if (pid_ == 0) {
            const int fd = ::open(outputFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            ::dup2(fd, 1);
            ::dup2(fd, 2);
            for (const auto& [k, v] : environment) ::setenv(k.c_str(), v.c_str(), 1);
            // The test runner may block or ignore signals; phasecast must start with defaults.
            std::signal(SIGINT, SIG_DFL);
            std::signal(SIGTERM, SIG_DFL);
            ::execl("/bin/sh", "sh", "-c", ("exec " + shellCommand).c_str(), static_cast<char*>(nullptr));
            ::_exit(127);
        }
    }
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    ~ChildProcess() {
        if (pid_ > 0 && !reaped_) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
    }

    int pid() const { return pid_; }
    void signal(int s) { ::kill(pid_, s); }
    bool running() {
        if (reaped_) return false;
        siginfo_t info{};
        // WNOWAIT: look without reaping it, wait() does that.
        return ::waitid(P_PID, id_t(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
    }

    // Waits up to `deadline`; kills it past the deadline (then finished is false).
    ChildResult wait(std::chrono::seconds deadline) {
        ChildResult r;
        rusage usage{};
        const auto until = started_ + deadline;
        for (;;) {
            const pid_t done = ::wait4(pid_, &status_, WNOHANG, &usage);
            if (done == pid_) {
                r.finished = true;
                break;
            }
            if (std::chrono::steady_clock::now() > until) {
                ::kill(pid_, SIGKILL);
                ::wait4(pid_, &status_, 0, &usage);
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        reaped_ = true;
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
        r.maxRssKiB = usage.ru_maxrss;
        if (WIFEXITED(status_)) r.exitCode = WEXITSTATUS(status_);
        if (WIFSIGNALED(status_)) r.signal = WTERMSIG(status_);
        std::ifstream in(outputFile_);
        r.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        return r;
    }

private:
    std::string outputFile_;
    std::chrono::steady_clock::time_point started_;
    pid_t pid_ = -1;
    int status_ = 0;
    bool reaped_ = false;
};

}  // namespace phasecast::test
