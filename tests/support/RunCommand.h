// Runs a binary of the build (phasecast by default: PHASECAST_BINARY) from a test and captures
// its exit code and output.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace phasecast::test {

struct CommandResult {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

// `binary arguments`, through the shell (arguments are quoted by the caller).
inline CommandResult runCommand(const std::string& binary, const std::string& arguments) {
    const std::string cmd = binary + " " + arguments + " 2>&1";
    CommandResult r;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), int(buf.size()), pipe)) r.output += buf.data();
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

#ifdef PHASECAST_BINARY
inline CommandResult runPhasecast(const std::string& arguments) { return runCommand(PHASECAST_BINARY, arguments); }
#endif

inline std::string quoted(const std::string& path) { return "'" + path + "'"; }

}  // namespace phasecast::test
