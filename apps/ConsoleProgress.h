// Progress of long operations on stderr. On a terminal: one line, rewritten in place. Written to
// a file or a pipe (a SLURM job's log, a script's capture): one line a stage and a line each
// tenth of it, so that the log reads line by line instead of as one line of carriage returns.
// Shown at the default and verbose log levels, not under `phasecast --quiet` (Log.h).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include <unistd.h>

namespace phasecast::app {

namespace log {
bool progressShown();  // Log.h, whose spdlog this header does not need
}

class ConsoleProgress {
public:
    explicit ConsoleProgress(bool enabled = true) : enabled_(enabled && log::progressShown()), terminal_(isatty(fileno(stderr)) == 1) {}
    ~ConsoleProgress() { finish(); }
    void operator()(double fraction, std::string_view what) {
        if (!enabled_) return;
        const int percent = int(fraction * 100.0 + 0.5);
        if (percent == last_ && what == lastWhat_) return;
        const bool stage = what != lastWhat_;
        const bool tenth = percent / 10 != last_ / 10;
        last_ = percent;
        lastWhat_ = std::string(what);
        if (terminal_) {
            std::fprintf(stderr, "\r%-40.40s %3d%%", lastWhat_.c_str(), percent);
            open_ = true;
        } else if (stage || tenth) {
            std::fprintf(stderr, "%-40.40s %3d%%\n", lastWhat_.c_str(), percent);
        }
        std::fflush(stderr);
    }
    void finish() {
        if (open_) std::fprintf(stderr, "\n");
        open_ = false;
    }

private:
    bool enabled_;
    bool terminal_;
    bool open_ = false;
    int last_ = -1;
    std::string lastWhat_;
};

}  // namespace phasecast::app
